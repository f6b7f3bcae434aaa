<!-- Written for tests/test_engine_geometry.py: eight CAVs 30 m apart on a 600 m ring (within
     the join gap, d + 2 s x 10 m/s + 10 m = 35 m: one platoon from the start). -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="loop_r0" edges="r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3"/>
    <route id="loop_r1" edges="r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0"/>
    <route id="loop_r2" edges="r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1"/>
    <route id="loop_r3" edges="r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2 r3 r0 r1 r2"/>
    <vehicle id="c0" type="cav" route="loop_r3" depart="0" departPos="130.0" departSpeed="10"/>
    <vehicle id="c1" type="cav" route="loop_r3" depart="0" departPos="100.0" departSpeed="10"/>
    <vehicle id="c2" type="cav" route="loop_r3" depart="0" departPos="70.0" departSpeed="10"/>
    <vehicle id="c3" type="cav" route="loop_r3" depart="0" departPos="40.0" departSpeed="10"/>
    <vehicle id="c4" type="cav" route="loop_r3" depart="0" departPos="10.0" departSpeed="10"/>
    <vehicle id="c5" type="cav" route="loop_r2" depart="0" departPos="127.0" departSpeed="10"/>
    <vehicle id="c6" type="cav" route="loop_r2" depart="0" departPos="97.0" departSpeed="10"/>
    <vehicle id="c7" type="cav" route="loop_r2" depart="0" departPos="67.0" departSpeed="10"/>
</routes>
