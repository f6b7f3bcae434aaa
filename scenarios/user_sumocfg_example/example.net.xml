<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T04:28:44.480795+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="example.nod.xml"/>
        <edge-files value="example.edg.xml"/>
    </input>

    <output>
        <output-file value="example.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id="road" from="west" to="east" priority="10">
        <lane id="road_0" index="0" allow="custom1" speed="40.00" length="2000.00" shape="0.00,-4.80 2000.00,-4.80"/>
        <lane id="road_1" index="1" disallow="custom1" speed="40.00" length="2000.00" shape="0.00,-1.60 2000.00,-1.60"/>
    </edge>

    <junction id="east" type="dead_end" x="2000.00" y="0.00" incLanes="road_0 road_1" intLanes="" shape="2000.00,-6.40 2000.00,0.00"/>
    <junction id="west" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>

</net>
