<!-- CAVs and human drivers along the arterial both ways, side-street traffic turning in and
     crossing; every vehicle meets red at one of the lights at some point. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="5"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="cav_eb" type="cav" from="w_j1" to="j2_e" begin="0" end="180" vehsPerHour="480" departLane="random" departSpeed="max"/>
    <flow id="cav_wb" type="cav" from="e_j2" to="j1_w" begin="0" end="180" vehsPerHour="240" departLane="random" departSpeed="max"/>
    <flow id="cav_turn" type="cav" from="s1_j1" to="j2_n2" begin="0" end="180" vehsPerHour="120" departSpeed="max"/>
    <flow id="human_eb" type="human" from="w_j1" to="j2_e" begin="0" end="180" vehsPerHour="360" departLane="random" departSpeed="max"/>
    <flow id="human_wb" type="human" from="e_j2" to="j1_w" begin="0" end="180" vehsPerHour="300" departLane="random" departSpeed="max"/>
    <flow id="human_ns1" type="human" from="n1_j1" to="j1_s1" begin="0" end="180" vehsPerHour="150" departSpeed="max"/>
    <flow id="human_sn2" type="human" from="s2_j2" to="j2_n2" begin="0" end="180" vehsPerHour="150" departSpeed="max"/>
</routes>
