<!-- Written for tests/test_engine_geometry.py: a platoon of four CAVs from the south turns
     left at a priority junction (it must yield), humans cross east-west on the main road. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0"/>
    <route id="left" edges="s_in c_w"/>
    <route id="east_west" edges="e_in c_w"/>
    <route id="west_east" edges="w_in c_e"/>
    <vehicle id="c1" type="cav" route="left" depart="0" departPos="120" departSpeed="10"/>
    <vehicle id="c2" type="cav" route="left" depart="0" departPos="100" departSpeed="10"/>
    <vehicle id="c3" type="cav" route="left" depart="0" departPos="80" departSpeed="10"/>
    <vehicle id="c4" type="cav" route="left" depart="0" departPos="60" departSpeed="10"/>
    <vehicle id="h0" type="human" route="west_east" depart="0" departPos="110" departSpeed="13.89"/>
    <flow id="we" type="human" route="west_east" begin="1" end="60" period="20" departSpeed="max"/>
    <flow id="ew" type="human" route="east_west" begin="3" end="60" period="25" departSpeed="max"/>
</routes>
