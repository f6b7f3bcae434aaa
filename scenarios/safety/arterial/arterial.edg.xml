<edges>
    <edge id="w_j1" from="w" to="j1" numLanes="2" speed="13.89" priority="2"/>
    <edge id="j1_j2" from="j1" to="j2" numLanes="2" speed="13.89" priority="2"/>
    <edge id="j2_e" from="j2" to="e" numLanes="2" speed="13.89" priority="2"/>
    <edge id="e_j2" from="e" to="j2" numLanes="2" speed="13.89" priority="2"/>
    <edge id="j2_j1" from="j2" to="j1" numLanes="2" speed="13.89" priority="2"/>
    <edge id="j1_w" from="j1" to="w" numLanes="2" speed="13.89" priority="2"/>
    <edge id="n1_j1" from="n1" to="j1" numLanes="1" speed="11.11" priority="1"/>
    <edge id="j1_n1" from="j1" to="n1" numLanes="1" speed="11.11" priority="1"/>
    <edge id="s1_j1" from="s1" to="j1" numLanes="1" speed="11.11" priority="1"/>
    <edge id="j1_s1" from="j1" to="s1" numLanes="1" speed="11.11" priority="1"/>
    <edge id="n2_j2" from="n2" to="j2" numLanes="1" speed="11.11" priority="1"/>
    <edge id="j2_n2" from="j2" to="n2" numLanes="1" speed="11.11" priority="1"/>
    <edge id="s2_j2" from="s2" to="j2" numLanes="1" speed="11.11" priority="1"/>
    <edge id="j2_s2" from="j2" to="s2" numLanes="1" speed="11.11" priority="1"/>
</edges>
