<edges>
  <edge id="main1" from="a" to="b" numLanes="2" speed="33.33"/>
  <edge id="ramp" from="r" to="b" numLanes="1" speed="22.22"/>
  <edge id="merge" from="b" to="c" numLanes="3" speed="33.33"/>
  <edge id="main2" from="c" to="d" numLanes="2" speed="33.33"/>
</edges>
