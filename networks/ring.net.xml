<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T04:18:19.896400+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,200.00,200.00" origBoundary="-200.00,-200.00,200.00,200.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" allow="custom1" speed="40.00" length="0.31" shape="204.79,-0.23 204.80,-0.10 204.80,-0.00 204.80,0.10 204.79,0.23"/>
        <lane id=":E_0_1" index="1" disallow="custom1" speed="40.00" length="0.31" shape="201.60,-0.08 201.60,-0.03 201.60,0.00 201.60,0.03 201.60,0.08"/>
    </edge>
    <edge id=":N_0" function="internal">
        <lane id=":N_0_0" index="0" allow="custom1" speed="40.00" length="0.31" shape="0.23,204.79 0.10,204.80 0.00,204.80 -0.10,204.80 -0.23,204.79"/>
        <lane id=":N_0_1" index="1" disallow="custom1" speed="40.00" length="0.31" shape="0.08,201.60 0.03,201.60 -0.00,201.60 -0.03,201.60 -0.08,201.60"/>
    </edge>
    <edge id=":S_0" function="internal">
        <lane id=":S_0_0" index="0" allow="custom1" speed="40.00" length="0.31" shape="-0.23,-204.79 -0.10,-204.80 -0.00,-204.80 0.10,-204.80 0.23,-204.79"/>
        <lane id=":S_0_1" index="1" disallow="custom1" speed="40.00" length="0.31" shape="-0.08,-201.60 -0.03,-201.60 0.00,-201.60 0.03,-201.60 0.08,-201.60"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" allow="custom1" speed="40.00" length="0.31" shape="-204.79,0.23 -204.80,0.10 -204.80,0.00 -204.80,-0.10 -204.79,-0.23"/>
        <lane id=":W_0_1" index="1" disallow="custom1" speed="40.00" length="0.31" shape="-201.60,0.08 -201.60,0.03 -201.60,-0.00 -201.60,-0.03 -201.60,-0.08"/>
    </edge>

    <edge id="EN" from="E" to="N" priority="10" shape="200.00,0.00 199.04,19.60 196.16,39.02 191.39,58.06 184.78,76.54 176.38,94.28 166.29,111.11 154.60,126.88 141.42,141.42 126.88,154.60 111.11,166.29 94.28,176.38 76.54,184.78 58.06,191.39 39.02,196.16 19.60,199.04 0.00,200.00">
        <lane id="EN_0" index="0" allow="custom1" speed="40.00" length="318.75" shape="204.79,0.23 203.82,20.07 200.87,39.96 195.99,59.45 189.22,78.38 180.62,96.55 170.29,113.78 158.32,129.93 144.82,144.82 129.93,158.32 113.78,170.29 96.55,180.62 78.38,189.22 59.45,195.99 39.96,200.87 20.07,203.82 0.23,204.79"/>
        <lane id="EN_1" index="1" disallow="custom1" speed="40.00" length="318.75" shape="201.60,0.08 200.63,19.76 197.73,39.33 192.92,58.52 186.26,77.15 177.79,95.04 167.62,112.00 155.84,127.90 142.55,142.55 127.90,155.84 112.00,167.62 95.04,177.79 77.15,186.26 58.52,192.92 39.33,197.73 19.76,200.63 0.08,201.60"/>
    </edge>
    <edge id="NW" from="N" to="W" priority="10" shape="0.00,200.00 -19.60,199.04 -39.02,196.16 -58.06,191.39 -76.54,184.78 -94.28,176.38 -111.11,166.29 -126.88,154.60 -141.42,141.42 -154.60,126.88 -166.29,111.11 -176.38,94.28 -184.78,76.54 -191.39,58.06 -196.16,39.02 -199.04,19.60 -200.00,0.00">
        <lane id="NW_0" index="0" allow="custom1" speed="40.00" length="318.75" shape="-0.23,204.79 -20.07,203.82 -39.96,200.87 -59.45,195.99 -78.38,189.22 -96.55,180.62 -113.78,170.29 -129.93,158.32 -144.82,144.82 -158.32,129.93 -170.29,113.78 -180.62,96.55 -189.22,78.38 -195.99,59.45 -200.87,39.96 -203.82,20.07 -204.79,0.23"/>
        <lane id="NW_1" index="1" disallow="custom1" speed="40.00" length="318.75" shape="-0.08,201.60 -19.76,200.63 -39.33,197.73 -58.52,192.92 -77.15,186.26 -95.04,177.79 -112.00,167.62 -127.90,155.84 -142.55,142.55 -155.84,127.90 -167.62,112.00 -177.79,95.04 -186.26,77.15 -192.92,58.52 -197.73,39.33 -200.63,19.76 -201.60,0.08"/>
    </edge>
    <edge id="SE" from="S" to="E" priority="10" shape="0.00,-200.00 19.60,-199.04 39.02,-196.16 58.06,-191.39 76.54,-184.78 94.28,-176.38 111.11,-166.29 126.88,-154.60 141.42,-141.42 154.60,-126.88 166.29,-111.11 176.38,-94.28 184.78,-76.54 191.39,-58.06 196.16,-39.02 199.04,-19.60 200.00,0.00">
        <lane id="SE_0" index="0" allow="custom1" speed="40.00" length="318.75" shape="0.23,-204.79 20.07,-203.82 39.96,-200.87 59.45,-195.99 78.38,-189.22 96.55,-180.62 113.78,-170.29 129.93,-158.32 144.82,-144.82 158.32,-129.93 170.29,-113.78 180.62,-96.55 189.22,-78.38 195.99,-59.45 200.87,-39.96 203.82,-20.07 204.79,-0.23"/>
        <lane id="SE_1" index="1" disallow="custom1" speed="40.00" length="318.75" shape="0.08,-201.60 19.76,-200.63 39.33,-197.73 58.52,-192.92 77.15,-186.26 95.04,-177.79 112.00,-167.62 127.90,-155.84 142.55,-142.55 155.84,-127.90 167.62,-112.00 177.79,-95.04 186.26,-77.15 192.92,-58.52 197.73,-39.33 200.63,-19.76 201.60,-0.08"/>
    </edge>
    <edge id="WS" from="W" to="S" priority="10" shape="-200.00,0.00 -199.04,-19.60 -196.16,-39.02 -191.39,-58.06 -184.78,-76.54 -176.38,-94.28 -166.29,-111.11 -154.60,-126.88 -141.42,-141.42 -126.88,-154.60 -111.11,-166.29 -94.28,-176.38 -76.54,-184.78 -58.06,-191.39 -39.02,-196.16 -19.60,-199.04 0.00,-200.00">
        <lane id="WS_0" index="0" allow="custom1" speed="40.00" length="318.75" shape="-204.79,-0.23 -203.82,-20.07 -200.87,-39.96 -195.99,-59.45 -189.22,-78.38 -180.62,-96.55 -170.29,-113.78 -158.32,-129.93 -144.82,-144.82 -129.93,-158.32 -113.78,-170.29 -96.55,-180.62 -78.38,-189.22 -59.45,-195.99 -39.96,-200.87 -20.07,-203.82 -0.23,-204.79"/>
        <lane id="WS_1" index="1" disallow="custom1" speed="40.00" length="318.75" shape="-201.60,-0.08 -200.63,-19.76 -197.73,-39.33 -192.92,-58.52 -186.26,-77.15 -177.79,-95.04 -167.62,-112.00 -155.84,-127.90 -142.55,-142.55 -127.90,-155.84 -112.00,-167.62 -95.04,-177.79 -77.15,-186.26 -58.52,-192.92 -39.33,-197.73 -19.76,-200.63 -0.08,-201.60"/>
    </edge>

    <junction id="E" type="priority" x="200.00" y="0.00" incLanes="SE_0 SE_1" intLanes=":E_0_0 :E_0_1" shape="206.39,-0.31 200.00,0.00 206.39,0.31 206.40,0.08 206.40,0.00 206.40,-0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N" type="priority" x="0.00" y="200.00" incLanes="EN_0 EN_1" intLanes=":N_0_0 :N_0_1" shape="0.31,206.39 -0.00,200.00 -0.31,206.39 -0.08,206.40 -0.00,206.40 0.08,206.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="S" type="priority" x="0.00" y="-200.00" incLanes="WS_0 WS_1" intLanes=":S_0_0 :S_0_1" shape="-0.00,-200.00 0.31,-206.39 0.08,-206.40 0.00,-206.40 -0.08,-206.40 -0.31,-206.39">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="-200.00" y="0.00" incLanes="NW_0 NW_1" intLanes=":W_0_0 :W_0_1" shape="-206.39,0.31 -200.00,-0.00 -206.39,-0.31 -206.40,-0.08 -206.40,-0.00 -206.40,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="EN" to="NW" fromLane="0" toLane="0" via=":N_0_0" dir="s" state="M"/>
    <connection from="EN" to="NW" fromLane="1" toLane="1" via=":N_0_1" dir="s" state="M"/>
    <connection from="NW" to="WS" fromLane="0" toLane="0" via=":W_0_0" dir="s" state="M"/>
    <connection from="NW" to="WS" fromLane="1" toLane="1" via=":W_0_1" dir="s" state="M"/>
    <connection from="SE" to="EN" fromLane="0" toLane="0" via=":E_0_0" dir="s" state="M"/>
    <connection from="SE" to="EN" fromLane="1" toLane="1" via=":E_0_1" dir="s" state="M"/>
    <connection from="WS" to="SE" fromLane="0" toLane="0" via=":S_0_0" dir="s" state="M"/>
    <connection from="WS" to="SE" fromLane="1" toLane="1" via=":S_0_1" dir="s" state="M"/>

    <connection from=":E_0" to="EN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_0" to="EN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":N_0" to="NW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_0" to="NW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S_0" to="SE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_0" to="SE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W_0" to="WS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_0" to="WS" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
