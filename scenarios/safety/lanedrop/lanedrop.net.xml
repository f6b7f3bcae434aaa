<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:39:32.080897+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lanedrop.nod.xml"/>
        <edge-files value="lanedrop.edg.xml"/>
        <connection-files value="lanedrop.con.xml"/>
    </input>

    <output>
        <output-file value="lanedrop.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1800.00,0.00" origBoundary="0.00,0.00,1800.00,0.00" projParameter="!"/>

    <edge id=":m_0" function="internal">
        <lane id=":m_0_0" index="0" speed="27.78" length="8.00" shape="996.00,-4.80 1004.00,-4.80"/>
        <lane id=":m_0_1" index="1" speed="27.78" length="8.00" shape="996.00,-1.60 1004.00,-1.60"/>
    </edge>

    <edge id="a" from="w" to="m" priority="-1">
        <lane id="a_0" index="0" speed="27.78" length="996.00" shape="0.00,-8.00 996.00,-8.00"/>
        <lane id="a_1" index="1" speed="27.78" length="996.00" shape="0.00,-4.80 996.00,-4.80"/>
        <lane id="a_2" index="2" speed="27.78" length="996.00" shape="0.00,-1.60 996.00,-1.60"/>
    </edge>
    <edge id="b" from="m" to="e" priority="-1">
        <lane id="b_0" index="0" speed="27.78" length="796.00" shape="1004.00,-4.80 1800.00,-4.80"/>
        <lane id="b_1" index="1" speed="27.78" length="796.00" shape="1004.00,-1.60 1800.00,-1.60"/>
    </edge>

    <junction id="e" type="dead_end" x="1800.00" y="0.00" incLanes="b_0 b_1" intLanes="" shape="1800.00,-6.40 1800.00,0.00"/>
    <junction id="m" type="priority" x="1000.00" y="0.00" incLanes="a_0 a_1 a_2" intLanes=":m_0_0 :m_0_1" shape="1004.00,0.00 1004.00,-6.40 1000.97,-7.23 999.03,-8.77 997.79,-9.36 996.00,-9.60 996.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>

    <connection from="a" to="b" fromLane="1" toLane="0" via=":m_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="2" toLane="1" via=":m_0_1" dir="s" state="M"/>

    <connection from=":m_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
