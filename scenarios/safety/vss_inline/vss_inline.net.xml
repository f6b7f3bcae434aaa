<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:39:56.672135+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="vss_inline.nod.xml"/>
        <edge-files value="vss_inline.edg.xml"/>
    </input>

    <output>
        <output-file value="vss_inline.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2300.00,0.00" origBoundary="0.00,0.00,2300.00,0.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="33.33" length="0.10" shape="800.00,-4.80 800.00,-4.80"/>
        <lane id=":m1_0_1" index="1" speed="33.33" length="0.10" shape="800.00,-1.60 800.00,-1.60"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="33.33" length="0.10" shape="1800.00,-4.80 1800.00,-4.80"/>
        <lane id=":m2_0_1" index="1" speed="33.33" length="0.10" shape="1800.00,-1.60 1800.00,-1.60"/>
    </edge>

    <edge id="a" from="w" to="m1" priority="-1">
        <lane id="a_0" index="0" speed="33.33" length="800.00" shape="0.00,-4.80 800.00,-4.80"/>
        <lane id="a_1" index="1" speed="33.33" length="800.00" shape="0.00,-1.60 800.00,-1.60"/>
    </edge>
    <edge id="b" from="m1" to="m2" priority="-1">
        <lane id="b_0" index="0" speed="33.33" length="1000.00" shape="800.00,-4.80 1800.00,-4.80"/>
        <lane id="b_1" index="1" speed="33.33" length="1000.00" shape="800.00,-1.60 1800.00,-1.60"/>
    </edge>
    <edge id="c" from="m2" to="e" priority="-1">
        <lane id="c_0" index="0" speed="33.33" length="500.00" shape="1800.00,-4.80 2300.00,-4.80"/>
        <lane id="c_1" index="1" speed="33.33" length="500.00" shape="1800.00,-1.60 2300.00,-1.60"/>
    </edge>

    <junction id="e" type="dead_end" x="2300.00" y="0.00" incLanes="c_0 c_1" intLanes="" shape="2300.00,-6.40 2300.00,0.00"/>
    <junction id="m1" type="priority" x="800.00" y="0.00" incLanes="a_0 a_1" intLanes=":m1_0_0 :m1_0_1" shape="800.00,0.00 800.00,-6.40 800.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="1800.00" y="0.00" incLanes="b_0 b_1" intLanes=":m2_0_0 :m2_0_1" shape="1800.00,0.00 1800.00,-6.40 1800.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="1" toLane="1" via=":m1_0_1" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="0" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="1" toLane="1" via=":m2_0_1" dir="s" state="M"/>

    <connection from=":m1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="c" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
