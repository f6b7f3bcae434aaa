<!-- CAVs and human drivers on the motorway and on the ramp; the ramp's vehicles must merge
     from the acceleration lane before it ends (250 m). -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <route id="main" edges="hw_in acc hw_out"/>
    <route id="merge" edges="ramp acc hw_out"/>
    <flow id="hw_cav" type="cav" route="main" begin="0" end="150" vehsPerHour="600" departLane="random" departSpeed="max"/>
    <flow id="hw_human" type="human" route="main" begin="0" end="150" vehsPerHour="900" departLane="random" departSpeed="max"/>
    <flow id="ramp_cav" type="cav" route="merge" begin="0" end="150" vehsPerHour="360" departSpeed="max"/>
    <flow id="ramp_human" type="human" route="merge" begin="0" end="150" vehsPerHour="240" departSpeed="max"/>
</routes>
