<!-- Written by hand for tests/test_engine_dynamic.py: CAVs on lane 0 and on lane 1 of the
     shared highway; only lane 0 is controlled (control_lanes), so a CAV on lane 1 is
     SUMO's until its own lane changes bring it to lane 0. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" speedDev="0.05" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="main" edges="hw_a hw_b"/>
    <flow id="low" type="cav" route="main" begin="0" end="100" vehsPerHour="900" departLane="0" departSpeed="max"/>
    <flow id="mid" type="cav" route="main" begin="0" end="100" vehsPerHour="600" departLane="1" departSpeed="max"/>
</routes>
