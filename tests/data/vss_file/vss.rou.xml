<!-- A platoon of three CAVs and a human car behind them on the highway's lane 0; both
     meet the sign on hw_b (15 m/s, then 25 m/s from t = 60 s); the human keeps to lane 1
     (no keep-right or speed-gain changes), so the platoon's head has nothing ahead. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedFactor="1" speedDev="0" sigma="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedFactor="1" speedDev="0" sigma="0" lcKeepRight="0" lcSpeedGain="0"/>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="c1" type="cav" route="main" depart="0" departLane="0" departPos="1100" departSpeed="25"/>
    <vehicle id="c2" type="cav" route="main" depart="0" departLane="0" departPos="1075" departSpeed="25"/>
    <vehicle id="c3" type="cav" route="main" depart="0" departLane="0" departPos="1050" departSpeed="25"/>
    <vehicle id="h1" type="human" route="main" depart="0" departLane="1" departPos="1100" departSpeed="25"/>
</routes>
