<!-- Written for tests/test_engine_geometry.py: eight CAVs on a 600 m ring. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="loop_r0" edges="r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3"/>
    <route id="loop_r1" edges="r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0"/>
    <route id="loop_r2" edges="r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1"/>
    <route id="loop_r3" edges="r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2"/>
    <vehicle id="c0" type="cav" route="loop_r3" depart="0" departPos="110.0" departSpeed="10"/>
    <vehicle id="c1" type="cav" route="loop_r3" depart="0" departPos="35.0" departSpeed="10"/>
    <vehicle id="c2" type="cav" route="loop_r2" depart="0" departPos="110.0" departSpeed="10"/>
    <vehicle id="c3" type="cav" route="loop_r2" depart="0" departPos="35.0" departSpeed="10"/>
    <vehicle id="c4" type="cav" route="loop_r1" depart="0" departPos="110.0" departSpeed="10"/>
    <vehicle id="c5" type="cav" route="loop_r1" depart="0" departPos="35.0" departSpeed="10"/>
    <vehicle id="c6" type="cav" route="loop_r0" depart="0" departPos="110.0" departSpeed="10"/>
    <vehicle id="c7" type="cav" route="loop_r0" depart="0" departPos="35.0" departSpeed="10"/>
</routes>
