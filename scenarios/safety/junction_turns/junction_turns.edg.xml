<edges>
    <edge id="w_in" from="w" to="c" numLanes="2" speed="13.89" priority="2"/>
    <edge id="c_w" from="c" to="w" numLanes="2" speed="13.89" priority="2"/>
    <edge id="e_in" from="e" to="c" numLanes="2" speed="13.89" priority="2"/>
    <edge id="c_e" from="c" to="e" numLanes="2" speed="13.89" priority="2"/>
    <edge id="n_in" from="n" to="c" numLanes="1" speed="11.11" priority="1"/>
    <edge id="c_n" from="c" to="n" numLanes="1" speed="11.11" priority="1"/>
    <edge id="s_in" from="s" to="c" numLanes="1" speed="11.11" priority="1"/>
    <edge id="c_s" from="c" to="s" numLanes="1" speed="11.11" priority="1"/>
</edges>
