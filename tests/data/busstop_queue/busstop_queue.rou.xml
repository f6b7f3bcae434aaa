<!-- Written by hand for tests/test_engine_stops.py: two CAV buses 10 s apart, each with a
     stop at the same bus stop; the first stands there 30 s, so the second arrives while it
     stands and SUMO holds it at the stop's last free place, behind the first. -->
<routes>
    <vType id="bus" vClass="bus" length="12" minGap="3" accel="1.2" decel="4" maxSpeed="13.89" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="3"/>
        <param key="platoon.vehicle.length_m" value="12"/>
    </vType>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="b1" type="bus" route="main" depart="0" departLane="0" departPos="100" departSpeed="13.89">
        <stop busStop="bs" duration="30"/>
    </vehicle>
    <vehicle id="b2" type="bus" route="main" depart="10" departLane="0" departPos="100" departSpeed="13.89">
        <stop busStop="bs" duration="10"/>
    </vehicle>
</routes>
