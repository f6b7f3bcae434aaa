<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:41:32.625665+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
    </input>

    <output>
        <output-file value="roundabout.net.xml"/>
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

    <edge id=":r_e_0" function="internal">
        <lane id=":r_e_0_0" index="0" speed="6.53" length="8.20" shape="336.32,301.60 334.13,301.90 332.47,302.82 331.35,304.34 330.76,306.47"/>
    </edge>
    <edge id=":r_e_1" function="internal">
        <lane id=":r_e_1_0" index="0" speed="6.53" length="8.20" shape="330.76,293.53 331.35,295.66 332.47,297.18 334.13,298.10 336.32,298.40"/>
    </edge>
    <edge id=":r_e_2" function="internal">
        <lane id=":r_e_2_0" index="0" speed="8.33" length="12.98" shape="330.76,293.53 331.13,296.95 331.25,300.00 331.13,303.05 330.76,306.47"/>
    </edge>
    <edge id=":r_n_0" function="internal">
        <lane id=":r_n_0_0" index="0" speed="6.53" length="8.20" shape="298.40,336.32 298.10,334.13 297.18,332.47 295.66,331.35 293.53,330.76"/>
    </edge>
    <edge id=":r_n_1" function="internal">
        <lane id=":r_n_1_0" index="0" speed="6.53" length="8.20" shape="306.47,330.76 304.34,331.35 302.82,332.47 301.90,334.13 301.60,336.32"/>
    </edge>
    <edge id=":r_n_2" function="internal">
        <lane id=":r_n_2_0" index="0" speed="8.33" length="12.98" shape="306.47,330.76 303.05,331.13 300.00,331.25 296.95,331.13 293.53,330.76"/>
    </edge>
    <edge id=":r_s_0" function="internal">
        <lane id=":r_s_0_0" index="0" speed="6.53" length="8.20" shape="301.60,263.68 301.90,265.87 302.82,267.53 304.34,268.65 306.47,269.24"/>
    </edge>
    <edge id=":r_s_1" function="internal">
        <lane id=":r_s_1_0" index="0" speed="6.53" length="8.20" shape="293.53,269.24 295.66,268.65 297.18,267.53 298.10,265.87 298.40,263.68"/>
    </edge>
    <edge id=":r_s_2" function="internal">
        <lane id=":r_s_2_0" index="0" speed="8.33" length="12.98" shape="293.53,269.24 296.95,268.87 300.00,268.75 303.05,268.87 306.47,269.24"/>
    </edge>
    <edge id=":r_w_0" function="internal">
        <lane id=":r_w_0_0" index="0" speed="6.53" length="8.20" shape="269.24,306.47 268.65,304.34 267.53,302.82 265.87,301.90 263.68,301.60"/>
    </edge>
    <edge id=":r_w_1" function="internal">
        <lane id=":r_w_1_0" index="0" speed="8.33" length="12.98" shape="269.24,306.47 268.87,303.05 268.75,300.00 268.87,296.95 269.24,293.53"/>
    </edge>
    <edge id=":r_w_2" function="internal">
        <lane id=":r_w_2_0" index="0" speed="6.53" length="8.20" shape="263.68,298.40 265.87,298.10 267.53,297.18 268.65,295.66 269.24,293.53"/>
    </edge>

    <edge id="e_in" from="e" to="r_e" priority="1">
        <lane id="e_in_0" index="0" speed="13.89" length="263.68" shape="600.00,301.60 336.32,301.60"/>
    </edge>
    <edge id="e_out" from="r_e" to="e" priority="1">
        <lane id="e_out_0" index="0" speed="13.89" length="263.68" shape="336.32,298.40 600.00,298.40"/>
    </edge>
    <edge id="n_in" from="n" to="r_n" priority="1">
        <lane id="n_in_0" index="0" speed="13.89" length="263.68" shape="298.40,600.00 298.40,336.32"/>
    </edge>
    <edge id="n_out" from="r_n" to="n" priority="1">
        <lane id="n_out_0" index="0" speed="13.89" length="263.68" shape="301.60,336.32 301.60,600.00"/>
    </edge>
    <edge id="r_e_r_n" from="r_e" to="r_n" priority="3" shape="330.00,300.00 328.98,307.76 325.98,315.00 321.21,321.21 315.00,325.98 307.76,328.98 300.00,330.00">
        <lane id="r_e_r_n_0" index="0" speed="8.33" length="36.46" shape="330.76,306.47 330.54,308.18 327.38,315.81 322.35,322.35 315.81,327.38 308.18,330.54 306.47,330.76"/>
    </edge>
    <edge id="r_n_r_w" from="r_n" to="r_w" priority="3" shape="300.00,330.00 292.24,328.98 285.00,325.98 278.79,321.21 274.02,315.00 271.02,307.76 270.00,300.00">
        <lane id="r_n_r_w_0" index="0" speed="8.33" length="36.46" shape="293.53,330.76 291.82,330.54 284.19,327.38 277.65,322.35 272.62,315.81 269.46,308.18 269.24,306.47"/>
    </edge>
    <edge id="r_s_r_e" from="r_s" to="r_e" priority="3" shape="300.00,270.00 307.76,271.02 315.00,274.02 321.21,278.79 325.98,285.00 328.98,292.24 330.00,300.00">
        <lane id="r_s_r_e_0" index="0" speed="8.33" length="36.46" shape="306.47,269.24 308.18,269.46 315.81,272.62 322.35,277.65 327.38,284.19 330.54,291.82 330.76,293.53"/>
    </edge>
    <edge id="r_w_r_s" from="r_w" to="r_s" priority="3" shape="270.00,300.00 271.02,292.24 274.02,285.00 278.79,278.79 285.00,274.02 292.24,271.02 300.00,270.00">
        <lane id="r_w_r_s_0" index="0" speed="8.33" length="36.46" shape="269.24,293.53 269.46,291.82 272.62,284.19 277.65,277.65 284.19,272.62 291.82,269.46 293.53,269.24"/>
    </edge>
    <edge id="s_in" from="s" to="r_s" priority="1">
        <lane id="s_in_0" index="0" speed="13.89" length="263.68" shape="301.60,0.00 301.60,263.68"/>
    </edge>
    <edge id="s_out" from="r_s" to="s" priority="1">
        <lane id="s_out_0" index="0" speed="13.89" length="263.68" shape="298.40,263.68 298.40,0.00"/>
    </edge>
    <edge id="w_in" from="w" to="r_w" priority="1">
        <lane id="w_in_0" index="0" speed="13.89" length="263.68" shape="0.00,298.40 263.68,298.40"/>
    </edge>
    <edge id="w_out" from="r_w" to="w" priority="1">
        <lane id="w_out_0" index="0" speed="13.89" length="263.68" shape="263.68,301.60 0.00,301.60"/>
    </edge>

    <junction id="e" type="dead_end" x="600.00" y="300.00" incLanes="e_out_0" intLanes="" shape="600.00,300.00 600.00,296.80 600.00,300.00"/>
    <junction id="n" type="dead_end" x="300.00" y="600.00" incLanes="n_out_0" intLanes="" shape="300.00,600.00 303.20,600.00 300.00,600.00"/>
    <junction id="r_e" type="priority" x="330.00" y="300.00" incLanes="e_in_0 r_s_r_e_0" intLanes=":r_e_0_0 :r_e_1_0 :r_e_2_0" shape="336.32,303.20 336.32,296.80 334.32,296.41 333.57,295.93 332.99,295.25 332.59,294.38 332.35,293.32 329.18,293.74 329.52,296.39 329.72,298.36 329.79,300.00 329.72,301.64 329.52,303.61 329.18,306.26 332.35,306.68 332.99,304.75 333.57,304.07 334.32,303.59 335.23,303.30">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r_n" type="priority" x="300.00" y="330.00" incLanes="n_in_0 r_e_r_n_0" intLanes=":r_n_0_0 :r_n_1_0 :r_n_2_0" shape="296.80,336.32 303.20,336.32 303.59,334.32 304.07,333.57 304.75,332.99 305.62,332.59 306.68,332.35 306.26,329.18 303.61,329.52 301.64,329.72 300.00,329.79 298.36,329.72 296.39,329.52 293.74,329.18 293.32,332.35 295.25,332.99 295.93,333.57 296.41,334.32 296.70,335.23">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r_s" type="priority" x="300.00" y="270.00" incLanes="s_in_0 r_w_r_s_0" intLanes=":r_s_0_0 :r_s_1_0 :r_s_2_0" shape="306.26,270.82 306.68,267.65 304.75,267.01 304.07,266.43 303.59,265.68 303.30,264.77 303.20,263.68 296.80,263.68 296.41,265.68 295.93,266.43 295.25,267.01 294.38,267.41 293.32,267.65 293.74,270.82 296.39,270.48 298.36,270.28 300.00,270.21 301.64,270.28 303.61,270.48">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r_w" type="priority" x="270.00" y="300.00" incLanes="r_n_r_w_0 w_in_0" intLanes=":r_w_0_0 :r_w_1_0 :r_w_2_0" shape="267.65,306.68 270.82,306.26 270.48,303.61 270.28,301.64 270.21,300.00 270.28,298.36 270.48,296.39 270.82,293.74 267.65,293.32 267.01,295.25 266.43,295.93 265.68,296.41 264.77,296.70 263.68,296.80 263.68,303.20 265.68,303.59 266.43,304.07 267.01,304.75 267.41,305.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="300.00" y="0.00" incLanes="s_out_0" intLanes="" shape="300.00,0.00 296.80,0.00 300.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="300.00" incLanes="w_out_0" intLanes="" shape="0.00,300.00 0.00,303.20 0.00,300.00"/>

    <connection from="e_in" to="r_e_r_n" fromLane="0" toLane="0" via=":r_e_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="n_in" to="r_n_r_w" fromLane="0" toLane="0" via=":r_n_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="r_e_r_n" to="n_out" fromLane="0" toLane="0" via=":r_n_1_0" dir="r" state="M"/>
    <connection from="r_e_r_n" to="r_n_r_w" fromLane="0" toLane="0" via=":r_n_2_0" dir="s" state="M"/>
    <connection from="r_n_r_w" to="w_out" fromLane="0" toLane="0" via=":r_w_0_0" dir="r" state="M"/>
    <connection from="r_n_r_w" to="r_w_r_s" fromLane="0" toLane="0" via=":r_w_1_0" dir="s" state="M"/>
    <connection from="r_s_r_e" to="e_out" fromLane="0" toLane="0" via=":r_e_1_0" dir="r" state="M"/>
    <connection from="r_s_r_e" to="r_e_r_n" fromLane="0" toLane="0" via=":r_e_2_0" dir="s" state="M"/>
    <connection from="r_w_r_s" to="s_out" fromLane="0" toLane="0" via=":r_s_1_0" dir="r" state="M"/>
    <connection from="r_w_r_s" to="r_s_r_e" fromLane="0" toLane="0" via=":r_s_2_0" dir="s" state="M"/>
    <connection from="s_in" to="r_s_r_e" fromLane="0" toLane="0" via=":r_s_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="w_in" to="r_w_r_s" fromLane="0" toLane="0" via=":r_w_2_0" dir="r" state="m" visibility="9.00"/>

    <connection from=":r_e_0" to="r_e_r_n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_e_1" to="e_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_e_2" to="r_e_r_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r_n_0" to="r_n_r_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_n_1" to="n_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_n_2" to="r_n_r_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r_s_0" to="r_s_r_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_s_1" to="s_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_s_2" to="r_s_r_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r_w_0" to="w_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r_w_1" to="r_w_r_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r_w_2" to="r_w_r_s" fromLane="0" toLane="0" dir="r" state="M"/>

    <roundabout nodes="r_e r_n r_s r_w" edges="r_e_r_n r_n_r_w r_s_r_e r_w_r_s"/>

</net>
