<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:40:59.774398+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="arterial.nod.xml"/>
        <edge-files value="arterial.edg.xml"/>
        <tllogic-files value="arterial.tll.xml"/>
    </input>

    <output>
        <output-file value="arterial.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,1300.00,400.00" origBoundary="0.00,-200.00,1300.00,200.00" projParameter="!"/>

    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" speed="6.51" length="9.03" shape="398.40,210.40 398.05,207.95 397.00,206.20 395.25,205.15 392.80,204.80"/>
    </edge>
    <edge id=":j1_1" function="internal">
        <lane id=":j1_1_0" index="0" speed="11.11" length="20.80" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":j1_2" function="internal">
        <lane id=":j1_2_0" index="0" speed="8.67" length="5.56" shape="398.40,210.40 398.95,205.15 399.06,204.89"/>
    </edge>
    <edge id=":j1_14" function="internal">
        <lane id=":j1_14_0" index="0" speed="8.67" length="11.29" shape="399.06,204.89 400.60,201.40 403.35,199.15 407.20,198.40"/>
    </edge>
    <edge id=":j1_3" function="internal">
        <lane id=":j1_3_0" index="0" speed="6.51" length="9.03" shape="407.20,204.80 404.75,205.15 403.00,206.20 401.95,207.95 401.60,210.40"/>
    </edge>
    <edge id=":j1_4" function="internal">
        <lane id=":j1_4_0" index="0" speed="13.89" length="14.40" shape="407.20,204.80 392.80,204.80"/>
        <lane id=":j1_4_1" index="1" speed="13.89" length="14.40" shape="407.20,201.60 392.80,201.60"/>
    </edge>
    <edge id=":j1_6" function="internal">
        <lane id=":j1_6_0" index="0" speed="8.67" length="3.71" shape="407.20,201.60 403.56,200.89"/>
    </edge>
    <edge id=":j1_15" function="internal">
        <lane id=":j1_15_0" index="0" speed="8.67" length="13.14" shape="403.56,200.89 403.35,200.85 400.60,198.60 398.95,194.85 398.40,189.60"/>
    </edge>
    <edge id=":j1_7" function="internal">
        <lane id=":j1_7_0" index="0" speed="6.51" length="9.03" shape="401.60,189.60 401.95,192.05 403.00,193.80 404.75,194.85 407.20,195.20"/>
    </edge>
    <edge id=":j1_8" function="internal">
        <lane id=":j1_8_0" index="0" speed="11.11" length="20.80" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":j1_9" function="internal">
        <lane id=":j1_9_0" index="0" speed="8.67" length="5.56" shape="401.60,189.60 401.05,194.85 400.94,195.11"/>
    </edge>
    <edge id=":j1_16" function="internal">
        <lane id=":j1_16_0" index="0" speed="8.67" length="11.29" shape="400.94,195.11 399.40,198.60 396.65,200.85 392.80,201.60"/>
    </edge>
    <edge id=":j1_10" function="internal">
        <lane id=":j1_10_0" index="0" speed="6.51" length="9.03" shape="392.80,195.20 395.25,194.85 397.00,193.80 398.05,192.05 398.40,189.60"/>
    </edge>
    <edge id=":j1_11" function="internal">
        <lane id=":j1_11_0" index="0" speed="13.89" length="14.40" shape="392.80,195.20 407.20,195.20"/>
        <lane id=":j1_11_1" index="1" speed="13.89" length="14.40" shape="392.80,198.40 407.20,198.40"/>
    </edge>
    <edge id=":j1_13" function="internal">
        <lane id=":j1_13_0" index="0" speed="8.67" length="3.71" shape="392.80,198.40 396.44,199.11"/>
    </edge>
    <edge id=":j1_17" function="internal">
        <lane id=":j1_17_0" index="0" speed="8.67" length="13.14" shape="396.44,199.11 396.65,199.15 399.40,201.40 401.05,205.15 401.60,210.40"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" speed="6.51" length="9.03" shape="798.40,210.40 798.05,207.95 797.00,206.20 795.25,205.15 792.80,204.80"/>
    </edge>
    <edge id=":j2_1" function="internal">
        <lane id=":j2_1_0" index="0" speed="11.11" length="20.80" shape="798.40,210.40 798.40,189.60"/>
    </edge>
    <edge id=":j2_2" function="internal">
        <lane id=":j2_2_0" index="0" speed="8.67" length="5.56" shape="798.40,210.40 798.95,205.15 799.06,204.89"/>
    </edge>
    <edge id=":j2_14" function="internal">
        <lane id=":j2_14_0" index="0" speed="8.67" length="11.29" shape="799.06,204.89 800.60,201.40 803.35,199.15 807.20,198.40"/>
    </edge>
    <edge id=":j2_3" function="internal">
        <lane id=":j2_3_0" index="0" speed="6.51" length="9.03" shape="807.20,204.80 804.75,205.15 803.00,206.20 801.95,207.95 801.60,210.40"/>
    </edge>
    <edge id=":j2_4" function="internal">
        <lane id=":j2_4_0" index="0" speed="13.89" length="14.40" shape="807.20,204.80 792.80,204.80"/>
        <lane id=":j2_4_1" index="1" speed="13.89" length="14.40" shape="807.20,201.60 792.80,201.60"/>
    </edge>
    <edge id=":j2_6" function="internal">
        <lane id=":j2_6_0" index="0" speed="8.67" length="3.71" shape="807.20,201.60 803.56,200.89"/>
    </edge>
    <edge id=":j2_15" function="internal">
        <lane id=":j2_15_0" index="0" speed="8.67" length="13.14" shape="803.56,200.89 803.35,200.85 800.60,198.60 798.95,194.85 798.40,189.60"/>
    </edge>
    <edge id=":j2_7" function="internal">
        <lane id=":j2_7_0" index="0" speed="6.51" length="9.03" shape="801.60,189.60 801.95,192.05 803.00,193.80 804.75,194.85 807.20,195.20"/>
    </edge>
    <edge id=":j2_8" function="internal">
        <lane id=":j2_8_0" index="0" speed="11.11" length="20.80" shape="801.60,189.60 801.60,210.40"/>
    </edge>
    <edge id=":j2_9" function="internal">
        <lane id=":j2_9_0" index="0" speed="8.67" length="5.56" shape="801.60,189.60 801.05,194.85 800.94,195.11"/>
    </edge>
    <edge id=":j2_16" function="internal">
        <lane id=":j2_16_0" index="0" speed="8.67" length="11.29" shape="800.94,195.11 799.40,198.60 796.65,200.85 792.80,201.60"/>
    </edge>
    <edge id=":j2_10" function="internal">
        <lane id=":j2_10_0" index="0" speed="6.51" length="9.03" shape="792.80,195.20 795.25,194.85 797.00,193.80 798.05,192.05 798.40,189.60"/>
    </edge>
    <edge id=":j2_11" function="internal">
        <lane id=":j2_11_0" index="0" speed="13.89" length="14.40" shape="792.80,195.20 807.20,195.20"/>
        <lane id=":j2_11_1" index="1" speed="13.89" length="14.40" shape="792.80,198.40 807.20,198.40"/>
    </edge>
    <edge id=":j2_13" function="internal">
        <lane id=":j2_13_0" index="0" speed="8.67" length="3.71" shape="792.80,198.40 796.44,199.11"/>
    </edge>
    <edge id=":j2_17" function="internal">
        <lane id=":j2_17_0" index="0" speed="8.67" length="13.14" shape="796.44,199.11 796.65,199.15 799.40,201.40 801.05,205.15 801.60,210.40"/>
    </edge>

    <edge id="e_j2" from="e" to="j2" priority="2">
        <lane id="e_j2_0" index="0" speed="13.89" length="492.80" shape="1300.00,204.80 807.20,204.80"/>
        <lane id="e_j2_1" index="1" speed="13.89" length="492.80" shape="1300.00,201.60 807.20,201.60"/>
    </edge>
    <edge id="j1_j2" from="j1" to="j2" priority="2">
        <lane id="j1_j2_0" index="0" speed="13.89" length="385.60" shape="407.20,195.20 792.80,195.20"/>
        <lane id="j1_j2_1" index="1" speed="13.89" length="385.60" shape="407.20,198.40 792.80,198.40"/>
    </edge>
    <edge id="j1_n1" from="j1" to="n1" priority="1">
        <lane id="j1_n1_0" index="0" speed="11.11" length="189.60" shape="401.60,210.40 401.60,400.00"/>
    </edge>
    <edge id="j1_s1" from="j1" to="s1" priority="1">
        <lane id="j1_s1_0" index="0" speed="11.11" length="189.60" shape="398.40,189.60 398.40,0.00"/>
    </edge>
    <edge id="j1_w" from="j1" to="w" priority="2">
        <lane id="j1_w_0" index="0" speed="13.89" length="392.80" shape="392.80,204.80 0.00,204.80"/>
        <lane id="j1_w_1" index="1" speed="13.89" length="392.80" shape="392.80,201.60 0.00,201.60"/>
    </edge>
    <edge id="j2_e" from="j2" to="e" priority="2">
        <lane id="j2_e_0" index="0" speed="13.89" length="492.80" shape="807.20,195.20 1300.00,195.20"/>
        <lane id="j2_e_1" index="1" speed="13.89" length="492.80" shape="807.20,198.40 1300.00,198.40"/>
    </edge>
    <edge id="j2_j1" from="j2" to="j1" priority="2">
        <lane id="j2_j1_0" index="0" speed="13.89" length="385.60" shape="792.80,204.80 407.20,204.80"/>
        <lane id="j2_j1_1" index="1" speed="13.89" length="385.60" shape="792.80,201.60 407.20,201.60"/>
    </edge>
    <edge id="j2_n2" from="j2" to="n2" priority="1">
        <lane id="j2_n2_0" index="0" speed="11.11" length="189.60" shape="801.60,210.40 801.60,400.00"/>
    </edge>
    <edge id="j2_s2" from="j2" to="s2" priority="1">
        <lane id="j2_s2_0" index="0" speed="11.11" length="189.60" shape="798.40,189.60 798.40,0.00"/>
    </edge>
    <edge id="n1_j1" from="n1" to="j1" priority="1">
        <lane id="n1_j1_0" index="0" speed="11.11" length="189.60" shape="398.40,400.00 398.40,210.40"/>
    </edge>
    <edge id="n2_j2" from="n2" to="j2" priority="1">
        <lane id="n2_j2_0" index="0" speed="11.11" length="189.60" shape="798.40,400.00 798.40,210.40"/>
    </edge>
    <edge id="s1_j1" from="s1" to="j1" priority="1">
        <lane id="s1_j1_0" index="0" speed="11.11" length="189.60" shape="401.60,0.00 401.60,189.60"/>
    </edge>
    <edge id="s2_j2" from="s2" to="j2" priority="1">
        <lane id="s2_j2_0" index="0" speed="11.11" length="189.60" shape="801.60,0.00 801.60,189.60"/>
    </edge>
    <edge id="w_j1" from="w" to="j1" priority="2">
        <lane id="w_j1_0" index="0" speed="13.89" length="392.80" shape="0.00,195.20 392.80,195.20"/>
        <lane id="w_j1_1" index="1" speed="13.89" length="392.80" shape="0.00,198.40 392.80,198.40"/>
    </edge>

    <tlLogic id="j1" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="21" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j2" type="static" programID="0" offset="29">
        <phase duration="33" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="21" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="e" type="dead_end" x="1300.00" y="200.00" incLanes="j2_e_0 j2_e_1" intLanes="" shape="1300.00,200.00 1300.00,193.60 1300.00,200.00"/>
    <junction id="j1" type="traffic_light" x="400.00" y="200.00" incLanes="n1_j1_0 j2_j1_0 j2_j1_1 s1_j1_0 w_j1_0 w_j1_1" intLanes=":j1_0_0 :j1_1_0 :j1_14_0 :j1_3_0 :j1_4_0 :j1_4_1 :j1_15_0 :j1_7_0 :j1_8_0 :j1_16_0 :j1_10_0 :j1_11_0 :j1_11_1 :j1_17_0" shape="396.80,210.40 403.20,210.40 403.64,208.18 404.20,207.40 404.98,206.84 405.98,206.51 407.20,206.40 407.20,193.60 404.98,193.16 404.20,192.60 403.64,191.82 403.31,190.82 403.20,189.60 396.80,189.60 396.36,191.82 395.80,192.60 395.02,193.16 394.02,193.49 392.80,193.60 392.80,206.40 395.02,206.84 395.80,207.40 396.36,208.18 396.69,209.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="j2" type="traffic_light" x="800.00" y="200.00" incLanes="n2_j2_0 e_j2_0 e_j2_1 s2_j2_0 j1_j2_0 j1_j2_1" intLanes=":j2_0_0 :j2_1_0 :j2_14_0 :j2_3_0 :j2_4_0 :j2_4_1 :j2_15_0 :j2_7_0 :j2_8_0 :j2_16_0 :j2_10_0 :j2_11_0 :j2_11_1 :j2_17_0" shape="796.80,210.40 803.20,210.40 803.64,208.18 804.20,207.40 804.98,206.84 805.98,206.51 807.20,206.40 807.20,193.60 804.98,193.16 804.20,192.60 803.64,191.82 803.31,190.82 803.20,189.60 796.80,189.60 796.36,191.82 795.80,192.60 795.02,193.16 794.02,193.49 792.80,193.60 792.80,206.40 795.02,206.84 795.80,207.40 796.36,208.18 796.69,209.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="n1" type="dead_end" x="400.00" y="400.00" incLanes="j1_n1_0" intLanes="" shape="400.00,400.00 403.20,400.00 400.00,400.00"/>
    <junction id="n2" type="dead_end" x="800.00" y="400.00" incLanes="j2_n2_0" intLanes="" shape="800.00,400.00 803.20,400.00 800.00,400.00"/>
    <junction id="s1" type="dead_end" x="400.00" y="0.00" incLanes="j1_s1_0" intLanes="" shape="400.00,0.00 396.80,0.00 400.00,0.00"/>
    <junction id="s2" type="dead_end" x="800.00" y="0.00" incLanes="j2_s2_0" intLanes="" shape="800.00,0.00 796.80,0.00 800.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="200.00" incLanes="j1_w_0 j1_w_1" intLanes="" shape="0.00,200.00 0.00,206.40 0.00,200.00"/>

    <junction id=":j1_14_0" type="internal" x="399.06" y="204.89" incLanes=":j1_2_0 s1_j1_0" intLanes=":j1_4_0 :j1_4_1 :j1_6_0 :j1_7_0 :j1_8_0 :j1_11_0 :j1_11_1 :j1_13_0"/>
    <junction id=":j1_15_0" type="internal" x="403.56" y="200.89" incLanes=":j1_6_0 w_j1_0 w_j1_1" intLanes=":j1_1_0 :j1_2_0 :j1_8_0 :j1_9_0 :j1_10_0 :j1_11_0 :j1_11_1"/>
    <junction id=":j1_16_0" type="internal" x="400.94" y="195.11" incLanes=":j1_9_0 n1_j1_0" intLanes=":j1_0_0 :j1_1_0 :j1_4_0 :j1_4_1 :j1_6_0 :j1_11_0 :j1_11_1 :j1_13_0"/>
    <junction id=":j1_17_0" type="internal" x="396.44" y="199.11" incLanes=":j1_13_0 j2_j1_0 j2_j1_1" intLanes=":j1_1_0 :j1_2_0 :j1_3_0 :j1_4_0 :j1_4_1 :j1_8_0 :j1_9_0"/>
    <junction id=":j2_14_0" type="internal" x="799.06" y="204.89" incLanes=":j2_2_0 s2_j2_0" intLanes=":j2_4_0 :j2_4_1 :j2_6_0 :j2_7_0 :j2_8_0 :j2_11_0 :j2_11_1 :j2_13_0"/>
    <junction id=":j2_15_0" type="internal" x="803.56" y="200.89" incLanes=":j2_6_0 j1_j2_0 j1_j2_1" intLanes=":j2_1_0 :j2_2_0 :j2_8_0 :j2_9_0 :j2_10_0 :j2_11_0 :j2_11_1"/>
    <junction id=":j2_16_0" type="internal" x="800.94" y="195.11" incLanes=":j2_9_0 n2_j2_0" intLanes=":j2_0_0 :j2_1_0 :j2_4_0 :j2_4_1 :j2_6_0 :j2_11_0 :j2_11_1 :j2_13_0"/>
    <junction id=":j2_17_0" type="internal" x="796.44" y="199.11" incLanes=":j2_13_0 e_j2_0 e_j2_1" intLanes=":j2_1_0 :j2_2_0 :j2_3_0 :j2_4_0 :j2_4_1 :j2_8_0 :j2_9_0"/>

    <connection from="e_j2" to="j2_n2" fromLane="0" toLane="0" via=":j2_3_0" tl="j2" linkIndex="3" dir="r" state="O"/>
    <connection from="e_j2" to="j2_j1" fromLane="0" toLane="0" via=":j2_4_0" tl="j2" linkIndex="4" dir="s" state="O"/>
    <connection from="e_j2" to="j2_j1" fromLane="1" toLane="1" via=":j2_4_1" tl="j2" linkIndex="5" dir="s" state="O"/>
    <connection from="e_j2" to="j2_s2" fromLane="1" toLane="0" via=":j2_6_0" tl="j2" linkIndex="6" dir="l" state="o"/>
    <connection from="j1_j2" to="j2_s2" fromLane="0" toLane="0" via=":j2_10_0" tl="j2" linkIndex="10" dir="r" state="O"/>
    <connection from="j1_j2" to="j2_e" fromLane="0" toLane="0" via=":j2_11_0" tl="j2" linkIndex="11" dir="s" state="O"/>
    <connection from="j1_j2" to="j2_e" fromLane="1" toLane="1" via=":j2_11_1" tl="j2" linkIndex="12" dir="s" state="O"/>
    <connection from="j1_j2" to="j2_n2" fromLane="1" toLane="0" via=":j2_13_0" tl="j2" linkIndex="13" dir="l" state="o"/>
    <connection from="j2_j1" to="j1_n1" fromLane="0" toLane="0" via=":j1_3_0" tl="j1" linkIndex="3" dir="r" state="O"/>
    <connection from="j2_j1" to="j1_w" fromLane="0" toLane="0" via=":j1_4_0" tl="j1" linkIndex="4" dir="s" state="O"/>
    <connection from="j2_j1" to="j1_w" fromLane="1" toLane="1" via=":j1_4_1" tl="j1" linkIndex="5" dir="s" state="O"/>
    <connection from="j2_j1" to="j1_s1" fromLane="1" toLane="0" via=":j1_6_0" tl="j1" linkIndex="6" dir="l" state="o"/>
    <connection from="n1_j1" to="j1_w" fromLane="0" toLane="0" via=":j1_0_0" tl="j1" linkIndex="0" dir="r" state="o"/>
    <connection from="n1_j1" to="j1_s1" fromLane="0" toLane="0" via=":j1_1_0" tl="j1" linkIndex="1" dir="s" state="o"/>
    <connection from="n1_j1" to="j1_j2" fromLane="0" toLane="1" via=":j1_2_0" tl="j1" linkIndex="2" dir="l" state="o"/>
    <connection from="n2_j2" to="j2_j1" fromLane="0" toLane="0" via=":j2_0_0" tl="j2" linkIndex="0" dir="r" state="o"/>
    <connection from="n2_j2" to="j2_s2" fromLane="0" toLane="0" via=":j2_1_0" tl="j2" linkIndex="1" dir="s" state="o"/>
    <connection from="n2_j2" to="j2_e" fromLane="0" toLane="1" via=":j2_2_0" tl="j2" linkIndex="2" dir="l" state="o"/>
    <connection from="s1_j1" to="j1_j2" fromLane="0" toLane="0" via=":j1_7_0" tl="j1" linkIndex="7" dir="r" state="o"/>
    <connection from="s1_j1" to="j1_n1" fromLane="0" toLane="0" via=":j1_8_0" tl="j1" linkIndex="8" dir="s" state="o"/>
    <connection from="s1_j1" to="j1_w" fromLane="0" toLane="1" via=":j1_9_0" tl="j1" linkIndex="9" dir="l" state="o"/>
    <connection from="s2_j2" to="j2_e" fromLane="0" toLane="0" via=":j2_7_0" tl="j2" linkIndex="7" dir="r" state="o"/>
    <connection from="s2_j2" to="j2_n2" fromLane="0" toLane="0" via=":j2_8_0" tl="j2" linkIndex="8" dir="s" state="o"/>
    <connection from="s2_j2" to="j2_j1" fromLane="0" toLane="1" via=":j2_9_0" tl="j2" linkIndex="9" dir="l" state="o"/>
    <connection from="w_j1" to="j1_s1" fromLane="0" toLane="0" via=":j1_10_0" tl="j1" linkIndex="10" dir="r" state="O"/>
    <connection from="w_j1" to="j1_j2" fromLane="0" toLane="0" via=":j1_11_0" tl="j1" linkIndex="11" dir="s" state="O"/>
    <connection from="w_j1" to="j1_j2" fromLane="1" toLane="1" via=":j1_11_1" tl="j1" linkIndex="12" dir="s" state="O"/>
    <connection from="w_j1" to="j1_n1" fromLane="1" toLane="0" via=":j1_13_0" tl="j1" linkIndex="13" dir="l" state="o"/>

    <connection from=":j1_0" to="j1_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j1_1" to="j1_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_2" to="j1_j2" fromLane="0" toLane="1" via=":j1_14_0" dir="l" state="m"/>
    <connection from=":j1_14" to="j1_j2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j1_3" to="j1_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j1_4" to="j1_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_4" to="j1_w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j1_6" to="j1_s1" fromLane="0" toLane="0" via=":j1_15_0" dir="l" state="m"/>
    <connection from=":j1_15" to="j1_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j1_7" to="j1_j2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j1_8" to="j1_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_9" to="j1_w" fromLane="0" toLane="1" via=":j1_16_0" dir="l" state="m"/>
    <connection from=":j1_16" to="j1_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j1_10" to="j1_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j1_11" to="j1_j2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_11" to="j1_j2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j1_13" to="j1_n1" fromLane="0" toLane="0" via=":j1_17_0" dir="l" state="m"/>
    <connection from=":j1_17" to="j1_n1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j2_0" to="j2_j1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j2_1" to="j2_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_2" to="j2_e" fromLane="0" toLane="1" via=":j2_14_0" dir="l" state="m"/>
    <connection from=":j2_14" to="j2_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j2_3" to="j2_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j2_4" to="j2_j1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_4" to="j2_j1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j2_6" to="j2_s2" fromLane="0" toLane="0" via=":j2_15_0" dir="l" state="m"/>
    <connection from=":j2_15" to="j2_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j2_7" to="j2_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j2_8" to="j2_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_9" to="j2_j1" fromLane="0" toLane="1" via=":j2_16_0" dir="l" state="m"/>
    <connection from=":j2_16" to="j2_j1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j2_10" to="j2_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j2_11" to="j2_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_11" to="j2_e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j2_13" to="j2_n2" fromLane="0" toLane="0" via=":j2_17_0" dir="l" state="m"/>
    <connection from=":j2_17" to="j2_n2" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
