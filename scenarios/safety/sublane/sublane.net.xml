<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:41:13.842767+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="sublane.nod.xml"/>
        <edge-files value="sublane.edg.xml"/>
        <tllogic-files value="sublane.tll.xml"/>
    </input>

    <output>
        <output-file value="sublane.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,900.00,0.00" origBoundary="0.00,0.00,900.00,0.00" projParameter="!"/>

    <edge id=":j_0" function="internal">
        <lane id=":j_0_0" index="0" speed="13.89" length="0.10" width="3.50" shape="500.00,-5.25 500.00,-5.25"/>
        <lane id=":j_0_1" index="1" speed="13.89" length="0.10" width="3.50" shape="500.00,-1.75 500.00,-1.75"/>
    </edge>

    <edge id="a" from="w" to="j" priority="-1">
        <lane id="a_0" index="0" speed="13.89" length="500.00" width="3.50" shape="0.00,-5.25 500.00,-5.25"/>
        <lane id="a_1" index="1" speed="13.89" length="500.00" width="3.50" shape="0.00,-1.75 500.00,-1.75"/>
    </edge>
    <edge id="b" from="j" to="e" priority="-1">
        <lane id="b_0" index="0" speed="13.89" length="400.00" width="3.50" shape="500.00,-5.25 900.00,-5.25"/>
        <lane id="b_1" index="1" speed="13.89" length="400.00" width="3.50" shape="500.00,-1.75 900.00,-1.75"/>
    </edge>

    <tlLogic id="j" type="static" programID="0" offset="40">
        <phase duration="30" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="27" state="rr"/>
    </tlLogic>

    <junction id="e" type="dead_end" x="900.00" y="0.00" incLanes="b_0 b_1" intLanes="" shape="900.00,-7.00 900.00,0.00"/>
    <junction id="j" type="traffic_light" x="500.00" y="0.00" incLanes="a_0 a_1" intLanes=":j_0_0 :j_0_1" shape="500.00,0.00 500.00,-7.00 500.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":j_0_0" tl="j" linkIndex="0" dir="s" state="O"/>
    <connection from="a" to="b" fromLane="1" toLane="1" via=":j_0_1" tl="j" linkIndex="1" dir="s" state="O"/>

    <connection from=":j_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
