<edges>
    <edge id="a" from="w" to="m" numLanes="3" speed="27.78"/>
    <edge id="b" from="m" to="e" numLanes="2" speed="27.78"/>
</edges>
