<!-- Written by hand for tests/test_engine_dynamic.py: two CAVs 4 s apart. With
     control_lanes = e_a, e_c the first is SUMO's on e_gap while the second, still on e_a,
     has it ahead; it comes back under the engine on e_c before the second leaves e_a. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedFactor="1">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="r" edges="e_a e_gap e_c"/>
    <vehicle id="c1" type="cav" route="r" depart="0" departSpeed="30"/>
    <vehicle id="c2" type="cav" route="r" depart="4" departSpeed="30"/>
</routes>
