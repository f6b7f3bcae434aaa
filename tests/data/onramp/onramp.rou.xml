<!-- Written by hand for tests/test_engine_safety.py: an on-ramp (one lane, 22.2 m/s) whose
     acceleration lane (merge_0, 250 m) ends beside a two-lane motorway; CAV and human flows
     on both. Plain sumo: 0 collisions, 0 emergency warnings. -->
<routes>
  <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0">
    <param key="platoon.preset" value="hybrid-5.2"/>
  </vType>
  <vType id="human" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"/>
  <route id="m" edges="main1 merge main2"/>
  <route id="rr" edges="ramp merge main2"/>
  <flow id="cm" type="cav" route="m" begin="0" end="200" vehsPerHour="1800" departLane="random" departSpeed="max"/>
  <flow id="hm" type="human" route="m" begin="0" end="200" vehsPerHour="800" departLane="random" departSpeed="max"/>
  <flow id="cr" type="cav" route="rr" begin="0" end="200" vehsPerHour="700" departSpeed="max"/>
  <flow id="hr" type="human" route="rr" begin="0" end="200" vehsPerHour="300" departSpeed="max"/>
</routes>
