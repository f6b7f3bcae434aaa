<edges>
    <edge id="r0" from="n0" to="n1" numLanes="1" speed="13.89"/>
    <edge id="r1" from="n1" to="n2" numLanes="1" speed="13.89"/>
    <edge id="r2" from="n2" to="n3" numLanes="1" speed="13.89"/>
    <edge id="r3" from="n3" to="n0" numLanes="1" speed="13.89"/>
</edges>
