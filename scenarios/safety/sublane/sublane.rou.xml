<!-- CAV cars, human cars and mopeds (which filter beside the cars in the sublane model)
     queueing at the red light at j. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <vType id="moped" vClass="moped" length="2" width="0.8" minGap="1" accel="2" decel="4.5" maxSpeed="12.5" latAlignment="arbitrary" sigma="0.5"/>
    <route id="main" edges="a b"/>
    <flow id="cav" type="cav" route="main" begin="0" end="180" vehsPerHour="540" departLane="random" departSpeed="max"/>
    <flow id="human" type="human" route="main" begin="0" end="180" vehsPerHour="400" departLane="random" departSpeed="max"/>
    <flow id="moped" type="moped" route="main" begin="0" end="180" vehsPerHour="300" departLane="random" departSpeed="max" departPosLat="random"/>
</routes>
