<!-- Written by hand for tests/test_engine_user_files.py, shaped like SUMO's CACC platoon
     test: a <flow> with begin="1", a number and a period, and no end (SUMO then ends it at
     the simulation's end). -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="5"/>
    </vType>
    <route id="main" edges="hw_a hw_b"/>
    <flow id="flow" type="cav" route="main" begin="1" number="4" period="2" departLane="0" departSpeed="20"/>
</routes>
