<!-- Written by hand for tests/test_engine_dynamic.py: CAVs that only a calibrator inserts. -->
<additional>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="main" edges="hw_a hw_b"/>
    <calibrator id="cal" edge="hw_a" pos="10">
        <flow begin="0" end="100" route="main" vehsPerHour="1200" speed="25" type="cav"/>
    </calibrator>
</additional>
