<!-- Written by hand for tests/test_engine_stops.py: on the shared highway, a platoon of
     three CAVs whose head has a 10 s <stop> at 600 m of hw_b (a CAV's own stop), and, 60 s
     later, a human bus with a 10 s stop at 800 m of hw_b and two CAVs right behind it. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.2" decel="4" maxSpeed="20" speedFactor="1" speedDev="0" sigma="0"/>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="c1" type="cav" route="main" depart="0" departLane="0" departPos="80" departSpeed="20">
        <stop lane="hw_b_0" endPos="600" duration="10"/>
    </vehicle>
    <vehicle id="c2" type="cav" route="main" depart="0" departLane="0" departPos="55" departSpeed="20"/>
    <vehicle id="c3" type="cav" route="main" depart="0" departLane="0" departPos="30" departSpeed="20"/>
    <vehicle id="bus" type="bus" route="main" depart="60" departLane="0" departPos="200" departSpeed="15">
        <stop lane="hw_b_0" endPos="800" duration="10"/>
    </vehicle>
    <vehicle id="d1" type="cav" route="main" depart="60" departLane="0" departPos="150" departSpeed="15"/>
    <vehicle id="d2" type="cav" route="main" depart="60" departLane="0" departPos="120" departSpeed="15"/>
</routes>
