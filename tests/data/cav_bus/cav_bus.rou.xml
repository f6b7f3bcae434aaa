<!-- Written by hand for tests/test_files_as_sumo_reads.py: a CAV bus (vType BUS, the
     vType id of issue 22's bus scenario) with two 10 s <stop>s on the shared highway, and a
     CAV car behind it (a flow, so SUMO names it car.0). Under speed mode 25 the engine sets
     each CAV's tau, and SUMO clones its vType as BUS@bus and car@car.0. -->
<routes>
    <vType id="BUS" vClass="bus" length="12" minGap="2.5" accel="1.2" decel="4" maxSpeed="20" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <vType id="car" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="bus" type="BUS" route="main" depart="0" departLane="0" departPos="100" departSpeed="15">
        <stop lane="hw_a_0" endPos="700" duration="10"/>
        <stop lane="hw_b_0" endPos="600" duration="10"/>
    </vehicle>
    <flow id="car" type="car" route="main" begin="0" end="1" number="1" departLane="1" departPos="50" departSpeed="20"/>
</routes>
