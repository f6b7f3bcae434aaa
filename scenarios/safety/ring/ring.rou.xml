<!-- Sixteen CAVs (pairs that can platoon) and eight human drivers (sigma 0.5, the dawdling of
     SUMO's ring tests) interleaved on the ring, four laps each (about 2.5 km), then they
     leave where they started. -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <route id="loop0" edges="r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7"/>
    <route id="loop1" edges="r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0"/>
    <route id="loop2" edges="r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1"/>
    <route id="loop3" edges="r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2"/>
    <route id="loop4" edges="r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3"/>
    <route id="loop5" edges="r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4"/>
    <route id="loop6" edges="r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5"/>
    <route id="loop7" edges="r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6 r7 r0 r1 r2 r3 r4 r5 r6"/>
    <vehicle id="cav0a" type="cav" route="loop0" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav0b" type="cav" route="loop0" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human0" type="human" route="loop0" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav1a" type="cav" route="loop1" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav1b" type="cav" route="loop1" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human1" type="human" route="loop1" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav2a" type="cav" route="loop2" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav2b" type="cav" route="loop2" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human2" type="human" route="loop2" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav3a" type="cav" route="loop3" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav3b" type="cav" route="loop3" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human3" type="human" route="loop3" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav4a" type="cav" route="loop4" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav4b" type="cav" route="loop4" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human4" type="human" route="loop4" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav5a" type="cav" route="loop5" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav5b" type="cav" route="loop5" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human5" type="human" route="loop5" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav6a" type="cav" route="loop6" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav6b" type="cav" route="loop6" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human6" type="human" route="loop6" depart="0" departPos="15" departSpeed="8"/>
    <vehicle id="cav7a" type="cav" route="loop7" depart="0" departPos="70" departSpeed="8"/>
    <vehicle id="cav7b" type="cav" route="loop7" depart="0" departPos="45" departSpeed="8"/>
    <vehicle id="human7" type="human" route="loop7" depart="0" departPos="15" departSpeed="8"/>
</routes>
