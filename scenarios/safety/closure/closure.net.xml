<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:39:20.362586+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="closure.nod.xml"/>
        <edge-files value="closure.edg.xml"/>
    </input>

    <output>
        <output-file value="closure.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="27.78" length="0.10" shape="1000.00,-8.00 1000.00,-8.00"/>
        <lane id=":m1_0_1" index="1" speed="27.78" length="0.10" shape="1000.00,-4.80 1000.00,-4.80"/>
        <lane id=":m1_0_2" index="2" speed="27.78" length="0.10" shape="1000.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="27.78" length="0.10" shape="1400.00,-8.00 1400.00,-8.00"/>
        <lane id=":m2_0_1" index="1" speed="27.78" length="0.10" shape="1400.00,-4.80 1400.00,-4.80"/>
        <lane id=":m2_0_2" index="2" speed="27.78" length="0.10" shape="1400.00,-1.60 1400.00,-1.60"/>
    </edge>

    <edge id="a" from="w" to="m1" priority="-1">
        <lane id="a_0" index="0" speed="27.78" length="1000.00" shape="0.00,-8.00 1000.00,-8.00"/>
        <lane id="a_1" index="1" speed="27.78" length="1000.00" shape="0.00,-4.80 1000.00,-4.80"/>
        <lane id="a_2" index="2" speed="27.78" length="1000.00" shape="0.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id="b" from="m1" to="m2" priority="-1">
        <lane id="b_0" index="0" speed="27.78" length="400.00" shape="1000.00,-8.00 1400.00,-8.00"/>
        <lane id="b_1" index="1" speed="27.78" length="400.00" shape="1000.00,-4.80 1400.00,-4.80"/>
        <lane id="b_2" index="2" speed="27.78" length="400.00" shape="1000.00,-1.60 1400.00,-1.60"/>
    </edge>
    <edge id="c" from="m2" to="e" priority="-1">
        <lane id="c_0" index="0" speed="27.78" length="600.00" shape="1400.00,-8.00 2000.00,-8.00"/>
        <lane id="c_1" index="1" speed="27.78" length="600.00" shape="1400.00,-4.80 2000.00,-4.80"/>
        <lane id="c_2" index="2" speed="27.78" length="600.00" shape="1400.00,-1.60 2000.00,-1.60"/>
    </edge>

    <junction id="e" type="dead_end" x="2000.00" y="0.00" incLanes="c_0 c_1 c_2" intLanes="" shape="2000.00,-9.60 2000.00,0.00"/>
    <junction id="m1" type="priority" x="1000.00" y="0.00" incLanes="a_0 a_1 a_2" intLanes=":m1_0_0 :m1_0_1 :m1_0_2" shape="1000.00,0.00 1000.00,-9.60 1000.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="1400.00" y="0.00" incLanes="b_0 b_1 b_2" intLanes=":m2_0_0 :m2_0_1 :m2_0_2" shape="1400.00,0.00 1400.00,-9.60 1400.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="1" toLane="1" via=":m1_0_1" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="2" toLane="2" via=":m1_0_2" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="0" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="1" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="2" toLane="2" via=":m2_0_2" dir="s" state="M"/>

    <connection from=":m1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m1_0" to="b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m2_0" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="c" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
