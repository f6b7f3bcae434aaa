<!-- CAVs and human drivers departing on all three lanes ahead of the lane drop. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <route id="main" edges="a b"/>
    <flow id="cav" type="cav" route="main" begin="0" end="150" vehsPerHour="720" departLane="random" departSpeed="max"/>
    <flow id="human" type="human" route="main" begin="0" end="150" vehsPerHour="720" departLane="random" departSpeed="max"/>
    <flow id="cav_right" type="cav" route="main" begin="5" end="150" vehsPerHour="240" departLane="0" departSpeed="max"/>
</routes>
