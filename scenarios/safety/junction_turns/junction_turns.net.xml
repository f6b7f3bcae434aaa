<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:41:49.340107+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="junction_turns.nod.xml"/>
        <edge-files value="junction_turns.edg.xml"/>
    </input>

    <output>
        <output-file value="junction_turns.net.xml"/>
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

    <location netOffset="300.00,300.00" convBoundary="0.00,0.00,600.00,600.00" origBoundary="-300.00,-300.00,300.00,300.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="6.51" length="9.03" shape="298.40,310.40 298.05,307.95 297.00,306.20 295.25,305.15 292.80,304.80"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" speed="11.11" length="20.80" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" speed="8.67" length="16.85" shape="298.40,310.40 298.95,305.15 300.60,301.40 303.35,299.15 307.20,298.40"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" speed="6.51" length="9.03" shape="307.20,304.80 304.75,305.15 303.00,306.20 301.95,307.95 301.60,310.40"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" speed="13.89" length="14.40" shape="307.20,304.80 292.80,304.80"/>
        <lane id=":c_4_1" index="1" speed="13.89" length="14.40" shape="307.20,301.60 292.80,301.60"/>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" speed="8.67" length="3.71" shape="307.20,301.60 303.56,300.89"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" speed="8.67" length="13.14" shape="303.56,300.89 303.35,300.85 300.60,298.60 298.95,294.85 298.40,289.60"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" speed="6.51" length="9.03" shape="301.60,289.60 301.95,292.05 303.00,293.80 304.75,294.85 307.20,295.20"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" speed="11.11" length="20.80" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" speed="8.67" length="16.85" shape="301.60,289.60 301.05,294.85 299.40,298.60 296.65,300.85 292.80,301.60"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" speed="6.51" length="9.03" shape="292.80,295.20 295.25,294.85 297.00,293.80 298.05,292.05 298.40,289.60"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" speed="13.89" length="14.40" shape="292.80,295.20 307.20,295.20"/>
        <lane id=":c_11_1" index="1" speed="13.89" length="14.40" shape="292.80,298.40 307.20,298.40"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" speed="8.67" length="3.71" shape="292.80,298.40 296.44,299.11"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" speed="8.67" length="13.14" shape="296.44,299.11 296.65,299.15 299.40,301.40 301.05,305.15 301.60,310.40"/>
    </edge>

    <edge id="c_e" from="c" to="e" priority="2">
        <lane id="c_e_0" index="0" speed="13.89" length="292.80" shape="307.20,295.20 600.00,295.20"/>
        <lane id="c_e_1" index="1" speed="13.89" length="292.80" shape="307.20,298.40 600.00,298.40"/>
    </edge>
    <edge id="c_n" from="c" to="n" priority="1">
        <lane id="c_n_0" index="0" speed="11.11" length="289.60" shape="301.60,310.40 301.60,600.00"/>
    </edge>
    <edge id="c_s" from="c" to="s" priority="1">
        <lane id="c_s_0" index="0" speed="11.11" length="289.60" shape="298.40,289.60 298.40,0.00"/>
    </edge>
    <edge id="c_w" from="c" to="w" priority="2">
        <lane id="c_w_0" index="0" speed="13.89" length="292.80" shape="292.80,304.80 0.00,304.80"/>
        <lane id="c_w_1" index="1" speed="13.89" length="292.80" shape="292.80,301.60 0.00,301.60"/>
    </edge>
    <edge id="e_in" from="e" to="c" priority="2">
        <lane id="e_in_0" index="0" speed="13.89" length="292.80" shape="600.00,304.80 307.20,304.80"/>
        <lane id="e_in_1" index="1" speed="13.89" length="292.80" shape="600.00,301.60 307.20,301.60"/>
    </edge>
    <edge id="n_in" from="n" to="c" priority="1">
        <lane id="n_in_0" index="0" speed="11.11" length="289.60" shape="298.40,600.00 298.40,310.40"/>
    </edge>
    <edge id="s_in" from="s" to="c" priority="1">
        <lane id="s_in_0" index="0" speed="11.11" length="289.60" shape="301.60,0.00 301.60,289.60"/>
    </edge>
    <edge id="w_in" from="w" to="c" priority="2">
        <lane id="w_in_0" index="0" speed="13.89" length="292.80" shape="0.00,295.20 292.80,295.20"/>
        <lane id="w_in_1" index="1" speed="13.89" length="292.80" shape="0.00,298.40 292.80,298.40"/>
    </edge>

    <junction id="c" type="priority" x="300.00" y="300.00" incLanes="n_in_0 e_in_0 e_in_1 s_in_0 w_in_0 w_in_1" intLanes=":c_0_0 :c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_4_1 :c_14_0 :c_7_0 :c_8_0 :c_9_0 :c_10_0 :c_11_0 :c_11_1 :c_15_0" shape="296.80,310.40 303.20,310.40 303.64,308.18 304.20,307.40 304.98,306.84 305.98,306.51 307.20,306.40 307.20,293.60 304.98,293.16 304.20,292.60 303.64,291.82 303.31,290.82 303.20,289.60 296.80,289.60 296.36,291.82 295.80,292.60 295.02,293.16 294.02,293.49 292.80,293.60 292.80,306.40 295.02,306.84 295.80,307.40 296.36,308.18 296.69,309.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="e" type="dead_end" x="600.00" y="300.00" incLanes="c_e_0 c_e_1" intLanes="" shape="600.00,300.00 600.00,293.60 600.00,300.00"/>
    <junction id="n" type="dead_end" x="300.00" y="600.00" incLanes="c_n_0" intLanes="" shape="300.00,600.00 303.20,600.00 300.00,600.00"/>
    <junction id="s" type="dead_end" x="300.00" y="0.00" incLanes="c_s_0" intLanes="" shape="300.00,0.00 296.80,0.00 300.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="300.00" incLanes="c_w_0 c_w_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00"/>

    <junction id=":c_14_0" type="internal" x="303.56" y="300.89" incLanes=":c_6_0 w_in_0 w_in_1" intLanes=":c_1_0 :c_2_0 :c_8_0 :c_9_0 :c_10_0 :c_11_0 :c_11_1"/>
    <junction id=":c_15_0" type="internal" x="296.44" y="299.11" incLanes=":c_13_0 e_in_0 e_in_1" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_4_1 :c_8_0 :c_9_0"/>

    <connection from="e_in" to="c_n" fromLane="0" toLane="0" via=":c_3_0" dir="r" state="M"/>
    <connection from="e_in" to="c_w" fromLane="0" toLane="0" via=":c_4_0" dir="s" state="M"/>
    <connection from="e_in" to="c_w" fromLane="1" toLane="1" via=":c_4_1" dir="s" state="M"/>
    <connection from="e_in" to="c_s" fromLane="1" toLane="0" via=":c_6_0" dir="l" state="m"/>
    <connection from="n_in" to="c_w" fromLane="0" toLane="0" via=":c_0_0" dir="r" state="m"/>
    <connection from="n_in" to="c_s" fromLane="0" toLane="0" via=":c_1_0" dir="s" state="m"/>
    <connection from="n_in" to="c_e" fromLane="0" toLane="1" via=":c_2_0" dir="l" state="m"/>
    <connection from="s_in" to="c_e" fromLane="0" toLane="0" via=":c_7_0" dir="r" state="m"/>
    <connection from="s_in" to="c_n" fromLane="0" toLane="0" via=":c_8_0" dir="s" state="m"/>
    <connection from="s_in" to="c_w" fromLane="0" toLane="1" via=":c_9_0" dir="l" state="m"/>
    <connection from="w_in" to="c_s" fromLane="0" toLane="0" via=":c_10_0" dir="r" state="M"/>
    <connection from="w_in" to="c_e" fromLane="0" toLane="0" via=":c_11_0" dir="s" state="M"/>
    <connection from="w_in" to="c_e" fromLane="1" toLane="1" via=":c_11_1" dir="s" state="M"/>
    <connection from="w_in" to="c_n" fromLane="1" toLane="0" via=":c_13_0" dir="l" state="m"/>

    <connection from=":c_0" to="c_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_1" to="c_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_2" to="c_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c_3" to="c_n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_4" to="c_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_4" to="c_w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_6" to="c_s" fromLane="0" toLane="0" via=":c_14_0" dir="l" state="m"/>
    <connection from=":c_14" to="c_s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c_7" to="c_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_8" to="c_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_9" to="c_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c_10" to="c_s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_11" to="c_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_11" to="c_e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_13" to="c_n" fromLane="0" toLane="0" via=":c_15_0" dir="l" state="m"/>
    <connection from=":c_15" to="c_n" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
