<edges>
    <edge id="a" from="w" to="m1" numLanes="3" speed="27.78"/>
    <edge id="b" from="m1" to="m2" numLanes="3" speed="27.78"/>
    <edge id="c" from="m2" to="e" numLanes="3" speed="27.78"/>
</edges>
