<!-- Written by hand for tests/test_engine_standstill.py: CS-based CAVs (cs-5.2, at most
     five a platoon) leave a depot at the start of the shared highway from standstill every
     3 s, SUMO's default speedFactor spread on (speedDev 0.1), among dawdling human drivers
     (Krauss, sigma 0.5) on every lane. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" sigma="0">
        <param key="platoon.preset" value="cs-5.2"/>
        <param key="platoon.n" value="5"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"/>
    <route id="main" edges="hw_a hw_b"/>
    <flow id="cavs" type="cav" route="main" begin="0" end="40" period="3" departLane="0" departPos="base" departSpeed="0"/>
    <flow id="humans" type="human" route="main" begin="0" end="60" period="4" departLane="random" departSpeed="max"/>
</routes>
