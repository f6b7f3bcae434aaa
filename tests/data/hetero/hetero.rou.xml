<!-- Written by hand for tests/test_engine_hetero.py: a car and a truck CAV of different
     lengths, actuation lags and braking, behind a steady human on the shared highway. -->
<routes>
    <vType id="car" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
    </vType>
    <vType id="truck" vClass="truck" length="12" minGap="3" accel="1.3" decel="4.0" maxSpeed="25" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.vehicle.actuation_lag_s" value="0.8"/>
    </vType>
    <vType id="slow" length="4.5" minGap="2.5" maxSpeed="20" speedDev="0" sigma="0" lcSpeedGain="0" lcKeepRight="0"/>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="slow" type="slow" route="main" depart="0" departLane="0" departPos="200" departSpeed="20"/>
    <vehicle id="c1" type="car" route="main" depart="0" departLane="0" departPos="160" departSpeed="20"/>
    <vehicle id="t2" type="truck" route="main" depart="0" departLane="0" departPos="120" departSpeed="20"/>
    <vehicle id="c3" type="car" route="main" depart="0" departLane="0" departPos="100" departSpeed="20"/>
    <vehicle id="t4" type="truck" route="main" depart="0" departLane="0" departPos="80" departSpeed="20"/>
</routes>
