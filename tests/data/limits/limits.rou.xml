<!-- Written by hand for tests/test_engine_limits.py: a platoon of three CAVs at the first
     edge's limit enters a zone with a lower limit. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="40" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <route id="r" edges="fast slow"/>
    <vehicle id="c1" type="cav" route="r" depart="0" departLane="0" departPos="300" departSpeed="30"/>
    <vehicle id="c2" type="cav" route="r" depart="0" departLane="0" departPos="290" departSpeed="30"/>
    <vehicle id="c3" type="cav" route="r" depart="0" departLane="0" departPos="280" departSpeed="30"/>
</routes>
