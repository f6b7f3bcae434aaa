<edges>
    <edge id="a" from="w" to="j" numLanes="2" speed="13.89" width="3.5"/>
    <edge id="b" from="j" to="e" numLanes="2" speed="13.89" width="3.5"/>
</edges>
