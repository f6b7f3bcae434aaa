<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T04:28:41.976810+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway.nod.xml"/>
        <edge-files value="highway.edg.xml"/>
    </input>

    <output>
        <output-file value="highway.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="true"/>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,3000.00,0.00" origBoundary="0.00,0.00,3000.00,0.00" projParameter="!"/>

    <edge id="hw_a" from="hw_start" to="hw_mid" priority="-1">
        <lane id="hw_a_0" index="0" speed="33.33" length="1500.00" shape="0.00,-8.00 1500.00,-8.00"/>
        <lane id="hw_a_1" index="1" speed="33.33" length="1500.00" shape="0.00,-4.80 1500.00,-4.80"/>
        <lane id="hw_a_2" index="2" speed="33.33" length="1500.00" shape="0.00,-1.60 1500.00,-1.60"/>
    </edge>
    <edge id="hw_b" from="hw_mid" to="hw_end" priority="-1">
        <lane id="hw_b_0" index="0" speed="33.33" length="1500.00" shape="1500.00,-8.00 3000.00,-8.00"/>
        <lane id="hw_b_1" index="1" speed="33.33" length="1500.00" shape="1500.00,-4.80 3000.00,-4.80"/>
        <lane id="hw_b_2" index="2" speed="33.33" length="1500.00" shape="1500.00,-1.60 3000.00,-1.60"/>
    </edge>

    <junction id="hw_end" type="dead_end" x="3000.00" y="0.00" incLanes="hw_b_0 hw_b_1 hw_b_2" intLanes="" shape="3000.00,-9.60 3000.00,0.00"/>
    <junction id="hw_mid" type="priority" x="1500.00" y="0.00" incLanes="hw_a_0 hw_a_1 hw_a_2" intLanes="" shape="1500.00,0.00 1500.00,-9.60 1500.00,0.00">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>
    <junction id="hw_start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>

    <connection from="hw_a" to="hw_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="hw_a" to="hw_b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="hw_a" to="hw_b" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
