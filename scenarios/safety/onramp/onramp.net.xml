<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:39:20.567942+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="onramp.nod.xml"/>
        <edge-files value="onramp.edg.xml"/>
        <connection-files value="onramp.con.xml"/>
    </input>

    <output>
        <output-file value="onramp.net.xml"/>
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

    <location netOffset="0.00,15.00" convBoundary="0.00,0.00,2250.00,15.00" origBoundary="0.00,-15.00,2250.00,0.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="27.77" length="7.09" shape="998.39,13.35 1001.54,7.00"/>
    </edge>
    <edge id=":m1_1" function="internal">
        <lane id=":m1_1_0" index="0" speed="33.33" length="3.10" shape="998.49,10.20 1001.54,10.20"/>
        <lane id=":m1_1_1" index="1" speed="33.33" length="3.10" shape="998.39,13.40 1001.54,13.40"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="33.33" length="8.00" shape="1246.00,10.20 1254.00,10.20"/>
        <lane id=":m2_0_1" index="1" speed="33.33" length="8.00" shape="1246.00,13.40 1254.00,13.40"/>
    </edge>

    <edge id="acc" from="m1" to="m2" priority="3">
        <lane id="acc_0" index="0" speed="33.33" length="244.46" acceleration="1" shape="1001.54,7.00 1246.00,7.00"/>
        <lane id="acc_1" index="1" speed="33.33" length="244.46" shape="1001.54,10.20 1246.00,10.20"/>
        <lane id="acc_2" index="2" speed="33.33" length="244.46" shape="1001.54,13.40 1246.00,13.40"/>
    </edge>
    <edge id="hw_in" from="w" to="m1" priority="3">
        <lane id="hw_in_0" index="0" speed="33.33" length="998.44" shape="0.00,10.20 998.49,10.20"/>
        <lane id="hw_in_1" index="1" speed="33.33" length="998.44" shape="0.00,13.40 998.39,13.40"/>
    </edge>
    <edge id="hw_out" from="m2" to="e" priority="3">
        <lane id="hw_out_0" index="0" speed="33.33" length="996.00" shape="1254.00,10.20 2250.00,10.20"/>
        <lane id="hw_out_1" index="1" speed="33.33" length="996.00" shape="1254.00,13.40 2250.00,13.40"/>
    </edge>
    <edge id="ramp" from="r" to="m1" priority="1">
        <lane id="ramp_0" index="0" speed="22.22" length="498.57" shape="500.05,-1.60 998.39,13.35"/>
    </edge>

    <junction id="e" type="dead_end" x="2250.00" y="15.00" incLanes="hw_out_0 hw_out_1" intLanes="" shape="2250.00,8.60 2250.00,15.00"/>
    <junction id="m1" type="priority" x="1000.00" y="15.00" incLanes="ramp_0 hw_in_0 hw_in_1" intLanes=":m1_0_0 :m1_1_0 :m1_1_1" shape="1001.54,15.00 1001.54,5.40 998.54,8.60 998.35,14.95">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="1250.00" y="15.00" incLanes="acc_0 acc_1 acc_2" intLanes=":m2_0_0 :m2_0_1" shape="1254.00,15.00 1254.00,8.60 1250.97,7.77 1249.03,6.23 1247.79,5.64 1246.00,5.40 1246.00,15.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r" type="dead_end" x="500.00" y="0.00" incLanes="" intLanes="" shape="500.00,0.00 500.10,-3.20"/>
    <junction id="w" type="dead_end" x="0.00" y="15.00" incLanes="" intLanes="" shape="0.00,15.00 0.00,8.60"/>

    <connection from="acc" to="hw_out" fromLane="1" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="acc" to="hw_out" fromLane="2" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="hw_in" to="acc" fromLane="0" toLane="1" via=":m1_1_0" dir="s" state="M"/>
    <connection from="hw_in" to="acc" fromLane="1" toLane="2" via=":m1_1_1" dir="s" state="M"/>
    <connection from="ramp" to="acc" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>

    <connection from=":m1_0" to="acc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_1" to="acc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_1" to="acc" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2_0" to="hw_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="hw_out" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
