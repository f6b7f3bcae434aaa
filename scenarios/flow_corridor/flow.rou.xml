<!-- CAVs from a flow and human drivers on a shared three-lane road: platoons form on
     the road, grow up to platoon.n, split when a human cuts in, and leave at the end. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedFactor="1" speedDev="0.05">
        <param key="platoon.system" value="hybrid"/>
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="6"/>
    </vType>
    <vType id="truck" vClass="truck" length="12" minGap="3" accel="1.3" decel="4" maxSpeed="25">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.vehicle.actuation_lag_s" value="0.8"/>
        <param key="platoon.vehicle.length_m" value="12"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <route id="main" edges="hw_a hw_b"/>
    <flow id="cavs" type="cav" route="main" begin="0" end="200" vehsPerHour="900" departLane="0" departSpeed="max"/>
    <flow id="trucks" type="truck" route="main" begin="0" end="200" vehsPerHour="120" departLane="0" departSpeed="max"/>
    <flow id="humans" type="human" route="main" begin="0" end="200" vehsPerHour="1200" departLane="random" departSpeed="max"/>
</routes>
