<!-- CAV buses (vClass bus, platoon params) on a loop through the grid with three stops each,
     CAV cars and human cars on trips across it (SUMO routes them). -->
<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0.05">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="4"/>
    </vType>
    <!-- either order of the two vTypes is fine: the pre-check checks each behind its own
         leader (it once chained them in file order and refused a car behind a bus) -->
    <vType id="bus" vClass="bus" length="12" minGap="3" accel="1.2" decel="4" sigma="0" speedDev="0">
        <param key="platoon.preset" value="hybrid-5.2"/>
        <param key="platoon.n" value="3"/>
        <param key="platoon.vehicle.length_m" value="12"/>
    </vType>
    <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <route id="bus_loop" edges="n10_n00 n00_n01 n01_n02 n02_n12 n12_n11 n11_n21 n21_n22"/>
    <flow id="buses" type="bus" route="bus_loop" begin="0" end="60" period="20">
        <stop busStop="bs_west" duration="15"/>
        <stop busStop="bs_north" duration="15"/>
        <stop busStop="bs_east" duration="15"/>
    </flow>
    <flow id="cav_we" type="cav" from="n01_n11" to="n11_n21" begin="0" end="150" vehsPerHour="300" departSpeed="max"/>
    <flow id="cav_sn" type="cav" from="n10_n11" to="n11_n12" begin="0" end="150" vehsPerHour="240" departSpeed="max"/>
    <flow id="human_ew" type="human" from="n21_n11" to="n11_n01" begin="0" end="150" vehsPerHour="300" departSpeed="max"/>
    <flow id="human_ns" type="human" from="n12_n11" to="n11_n10" begin="0" end="150" vehsPerHour="240" departSpeed="max"/>
    <flow id="human_turn" type="human" from="n00_n10" to="n21_n22" begin="0" end="150" vehsPerHour="200" departSpeed="max"/>
</routes>
