<!-- Written by hand for tests/test_engine_formation.py: a slow human leader on lane 0 of
     the shared highway, a platoon of three CAVs behind it, a fourth CAV that departs 8 s
     later and catches up, and a human on lane 1 that a probe forces into the platoon. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
        <param key="platoon.vehicle.standstill_gap_m" value="15"/>
    </vType>
    <vType id="slow" length="4.5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="20" speedFactor="1" speedDev="0" sigma="0" lcSpeedGain="0" lcKeepRight="0"/>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="20" speedFactor="1" speedDev="0" sigma="0" lcSpeedGain="0" lcKeepRight="0"/>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="slow" type="slow" route="main" depart="0" departLane="0" departPos="120" departSpeed="20"/>
    <vehicle id="c1" type="cav" route="main" depart="0" departLane="0" departPos="80" departSpeed="20"/>
    <vehicle id="c2" type="cav" route="main" depart="0" departLane="0" departPos="55" departSpeed="20"/>
    <vehicle id="c3" type="cav" route="main" depart="0" departLane="0" departPos="30" departSpeed="20"/>
    <vehicle id="cutter" type="human" route="main" depart="0" departLane="1" departPos="62" departSpeed="20"/>
    <vehicle id="c4" type="cav" route="main" depart="8" departLane="0" departPos="0" departSpeed="20"/>
    <vehicle id="c5" type="cav" route="main" depart="12" departLane="0" departPos="0" departSpeed="20"/>
</routes>
