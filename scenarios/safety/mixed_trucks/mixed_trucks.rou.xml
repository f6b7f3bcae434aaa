<!-- Cars and trucks mixed, CAV and human both: CAV trucks (12 m, 0.8 s actuation lag,
     25 m/s top speed) and CAV cars on the right lane and both, human cars and trucks. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="5"/>
    </vType>
    <vType id="cav_truck" vClass="truck" length="12" minGap="3" accel="1.3" decel="4" maxSpeed="25" sigma="0" speedDev="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
        <param key="platoon.vehicle.actuation_lag_s" value="0.8"/>
        <param key="platoon.vehicle.length_m" value="12"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <vType id="truck" vClass="truck" length="12" minGap="3" accel="1.1" decel="4" maxSpeed="25" sigma="0.5"/>
    <route id="main" edges="a b c"/>
    <flow id="cav_truck" type="cav_truck" route="main" begin="0" end="180" vehsPerHour="240" departLane="0" departSpeed="max"/>
    <flow id="cav" type="cav" route="main" begin="0" end="180" vehsPerHour="480" departLane="random" departSpeed="max"/>
    <flow id="truck" type="truck" route="main" begin="0" end="180" vehsPerHour="120" departLane="0" departSpeed="max"/>
    <flow id="human" type="human" route="main" begin="0" end="180" vehsPerHour="600" departLane="random" departSpeed="max"/>
</routes>
