<!-- CAVs and human drivers through the sign's zone while its limit drops and comes back. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="6"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <route id="main" edges="a b c"/>
    <flow id="cav" type="cav" route="main" begin="0" end="220" vehsPerHour="720" departLane="random" departSpeed="max"/>
    <flow id="human" type="human" route="main" begin="0" end="220" vehsPerHour="500" departLane="random" departSpeed="max"/>
</routes>
