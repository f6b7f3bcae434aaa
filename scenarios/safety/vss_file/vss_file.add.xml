<!-- A variable speed sign whose steps are in an external definition file (an input, read
     by SUMO like the sign itself; SUMO's docs "Definition using two files"). -->
<additional>
    <variableSpeedSign id="vss" lanes="b_0 b_1 b_2" file="vss_file.def.xml"/>
</additional>
