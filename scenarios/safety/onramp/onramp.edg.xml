<edges>
    <edge id="hw_in" from="w" to="m1" numLanes="2" speed="33.33" priority="3"/>
    <edge id="acc" from="m1" to="m2" numLanes="3" speed="33.33" priority="3"/>
    <edge id="hw_out" from="m2" to="e" numLanes="2" speed="33.33" priority="3"/>
    <edge id="ramp" from="r" to="m1" numLanes="1" speed="22.22" priority="1"/>
</edges>
