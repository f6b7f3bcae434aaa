<!-- CAVs and human drivers entering from all four arms, leaving by the next, the opposite or
     the third exit; entering vehicles yield to the circulating ones. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="cav_we" type="cav" from="w_in" to="e_out" begin="0" end="180" vehsPerHour="360" departSpeed="max"/>
    <flow id="cav_sn" type="cav" from="s_in" to="w_out" begin="0" end="180" vehsPerHour="240" departSpeed="max"/>
    <flow id="cav_en" type="cav" from="e_in" to="n_out" begin="0" end="180" vehsPerHour="180" departSpeed="max"/>
    <flow id="human_ew" type="human" from="e_in" to="w_out" begin="0" end="180" vehsPerHour="240" departSpeed="max"/>
    <flow id="human_ns" type="human" from="n_in" to="s_out" begin="0" end="180" vehsPerHour="240" departSpeed="max"/>
    <flow id="human_ws" type="human" from="w_in" to="s_out" begin="0" end="180" vehsPerHour="120" departSpeed="max"/>
</routes>
