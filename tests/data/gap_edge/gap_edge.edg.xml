<edges>
    <edge id="e_a" from="a" to="m1" numLanes="1" speed="30"/>
    <edge id="e_gap" from="m1" to="m2" numLanes="1" speed="30"/>
    <edge id="e_c" from="m2" to="b" numLanes="1" speed="30"/>
</edges>
