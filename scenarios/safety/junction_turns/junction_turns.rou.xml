<!-- Turning CAVs from the main road (left across the oncoming traffic, right) and from the
     minor road (left, straight, right: they yield), human drivers on every movement. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="cav_we" type="cav" from="w_in" to="c_e" begin="0" end="180" vehsPerHour="360" departLane="random" departSpeed="max"/>
    <flow id="cav_wn" type="cav" from="w_in" to="c_n" begin="0" end="180" vehsPerHour="120" departLane="1" departSpeed="max"/>
    <flow id="cav_es" type="cav" from="e_in" to="c_s" begin="0" end="180" vehsPerHour="120" departLane="1" departSpeed="max"/>
    <flow id="cav_sw" type="cav" from="s_in" to="c_w" begin="0" end="180" vehsPerHour="120" departSpeed="max"/>
    <flow id="cav_sn" type="cav" from="s_in" to="c_n" begin="0" end="180" vehsPerHour="120" departSpeed="max"/>
    <flow id="cav_ne" type="cav" from="n_in" to="c_e" begin="0" end="180" vehsPerHour="90" departSpeed="max"/>
    <flow id="human_ew" type="human" from="e_in" to="c_w" begin="0" end="180" vehsPerHour="400" departLane="random" departSpeed="max"/>
    <flow id="human_ws" type="human" from="w_in" to="c_s" begin="0" end="180" vehsPerHour="100" departLane="0" departSpeed="max"/>
    <flow id="human_ns" type="human" from="n_in" to="c_s" begin="0" end="180" vehsPerHour="100" departSpeed="max"/>
    <flow id="human_se" type="human" from="s_in" to="c_e" begin="0" end="180" vehsPerHour="60" departSpeed="max"/>
</routes>
