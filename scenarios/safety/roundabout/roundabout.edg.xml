<edges>
    <edge id="r_e_r_n" from="r_e" to="r_n" numLanes="1" speed="8.33" priority="3" shape="30.00,0.00 28.98,7.76 25.98,15.00 21.21,21.21 15.00,25.98 7.76,28.98 0.00,30.00"/>
    <edge id="r_n_r_w" from="r_n" to="r_w" numLanes="1" speed="8.33" priority="3" shape="0.00,30.00 -7.76,28.98 -15.00,25.98 -21.21,21.21 -25.98,15.00 -28.98,7.76 -30.00,0.00"/>
    <edge id="r_w_r_s" from="r_w" to="r_s" numLanes="1" speed="8.33" priority="3" shape="-30.00,0.00 -28.98,-7.76 -25.98,-15.00 -21.21,-21.21 -15.00,-25.98 -7.76,-28.98 -0.00,-30.00"/>
    <edge id="r_s_r_e" from="r_s" to="r_e" numLanes="1" speed="8.33" priority="3" shape="-0.00,-30.00 7.76,-28.98 15.00,-25.98 21.21,-21.21 25.98,-15.00 28.98,-7.76 30.00,-0.00"/>
    <edge id="e_in" from="e" to="r_e" numLanes="1" speed="13.89" priority="1"/>
    <edge id="e_out" from="r_e" to="e" numLanes="1" speed="13.89" priority="1"/>
    <edge id="n_in" from="n" to="r_n" numLanes="1" speed="13.89" priority="1"/>
    <edge id="n_out" from="r_n" to="n" numLanes="1" speed="13.89" priority="1"/>
    <edge id="w_in" from="w" to="r_w" numLanes="1" speed="13.89" priority="1"/>
    <edge id="w_out" from="r_w" to="w" numLanes="1" speed="13.89" priority="1"/>
    <edge id="s_in" from="s" to="r_s" numLanes="1" speed="13.89" priority="1"/>
    <edge id="s_out" from="r_s" to="s" numLanes="1" speed="13.89" priority="1"/>
    <roundabout nodes="r_e r_n r_w r_s" edges="r_e_r_n r_n_r_w r_w_r_s r_s_r_e"/>
</edges>
