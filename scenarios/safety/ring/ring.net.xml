<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:41:32.771099+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring.net.xml"/>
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

    <location netOffset="100.00,100.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="-100.00,-100.00,100.00,100.00" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="13.89" length="0.14" shape="201.60,99.93 201.60,100.07"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="13.89" length="0.14" shape="171.89,171.79 171.86,171.82 171.84,171.84 171.82,171.86 171.79,171.89"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="13.89" length="0.14" shape="100.07,201.60 99.93,201.60"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="13.89" length="0.14" shape="28.21,171.89 28.18,171.86 28.16,171.84 28.14,171.82 28.11,171.79"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="13.89" length="0.14" shape="-1.60,100.07 -1.60,99.93"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="13.89" length="0.14" shape="28.11,28.21 28.14,28.18 28.16,28.16 28.18,28.14 28.21,28.11"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="13.89" length="0.14" shape="99.93,-1.60 100.07,-1.60"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="13.89" length="0.14" shape="171.79,28.11 171.82,28.14 171.84,28.16 171.86,28.18 171.89,28.21"/>
    </edge>

    <edge id="r0" from="n0" to="n1" priority="-1" shape="200.00,100.00 199.62,108.72 198.48,117.36 196.59,125.88 193.97,134.20 190.63,142.26 186.60,150.00 181.92,157.36 176.60,164.28 170.71,170.71">
        <lane id="r0_0" index="0" speed="13.89" length="79.63" shape="201.60,100.07 201.22,108.86 200.06,117.64 198.14,126.29 195.48,134.75 192.08,142.94 187.99,150.80 183.23,158.28 177.83,165.31 171.89,171.79"/>
    </edge>
    <edge id="r1" from="n1" to="n2" priority="-1" shape="170.71,170.71 164.28,176.60 157.36,181.92 150.00,186.60 142.26,190.63 134.20,193.97 125.88,196.59 117.36,198.48 108.72,199.62 100.00,200.00">
        <lane id="r1_0" index="0" speed="13.89" length="79.63" shape="171.79,171.89 165.31,177.83 158.28,183.23 150.80,187.99 142.94,192.08 134.75,195.48 126.29,198.14 117.64,200.06 108.86,201.22 100.07,201.60"/>
    </edge>
    <edge id="r2" from="n2" to="n3" priority="-1" shape="100.00,200.00 91.28,199.62 82.64,198.48 74.12,196.59 65.80,193.97 57.74,190.63 50.00,186.60 42.64,181.92 35.72,176.60 29.29,170.71">
        <lane id="r2_0" index="0" speed="13.89" length="79.63" shape="99.93,201.60 91.14,201.22 82.36,200.06 73.71,198.14 65.25,195.48 57.06,192.08 49.20,187.99 41.72,183.23 34.69,177.83 28.21,171.89"/>
    </edge>
    <edge id="r3" from="n3" to="n4" priority="-1" shape="29.29,170.71 23.40,164.28 18.08,157.36 13.40,150.00 9.37,142.26 6.03,134.20 3.41,125.88 1.52,117.36 0.38,108.72 0.00,100.00">
        <lane id="r3_0" index="0" speed="13.89" length="79.63" shape="28.11,171.79 22.17,165.31 16.77,158.28 12.01,150.80 7.92,142.94 4.52,134.75 1.86,126.29 -0.06,117.64 -1.22,108.86 -1.60,100.07"/>
    </edge>
    <edge id="r4" from="n4" to="n5" priority="-1" shape="0.00,100.00 0.38,91.28 1.52,82.64 3.41,74.12 6.03,65.80 9.37,57.74 13.40,50.00 18.08,42.64 23.40,35.72 29.29,29.29">
        <lane id="r4_0" index="0" speed="13.89" length="79.63" shape="-1.60,99.93 -1.22,91.14 -0.06,82.36 1.86,73.71 4.52,65.25 7.92,57.06 12.01,49.20 16.77,41.72 22.17,34.69 28.11,28.21"/>
    </edge>
    <edge id="r5" from="n5" to="n6" priority="-1" shape="29.29,29.29 35.72,23.40 42.64,18.08 50.00,13.40 57.74,9.37 65.80,6.03 74.12,3.41 82.64,1.52 91.28,0.38 100.00,0.00">
        <lane id="r5_0" index="0" speed="13.89" length="79.63" shape="28.21,28.11 34.69,22.17 41.72,16.77 49.20,12.01 57.06,7.92 65.25,4.52 73.71,1.86 82.36,-0.06 91.14,-1.22 99.93,-1.60"/>
    </edge>
    <edge id="r6" from="n6" to="n7" priority="-1" shape="100.00,0.00 108.72,0.38 117.36,1.52 125.88,3.41 134.20,6.03 142.26,9.37 150.00,13.40 157.36,18.08 164.28,23.40 170.71,29.29">
        <lane id="r6_0" index="0" speed="13.89" length="79.63" shape="100.07,-1.60 108.86,-1.22 117.64,-0.06 126.29,1.86 134.75,4.52 142.94,7.92 150.80,12.01 158.28,16.77 165.31,22.17 171.79,28.11"/>
    </edge>
    <edge id="r7" from="n7" to="n0" priority="-1" shape="170.71,29.29 176.60,35.72 181.92,42.64 186.60,50.00 190.63,57.74 193.97,65.80 196.59,74.12 198.48,82.64 199.62,91.28 200.00,100.00">
        <lane id="r7_0" index="0" speed="13.89" length="79.63" shape="171.89,28.21 177.83,34.69 183.23,41.72 187.99,49.20 192.08,57.06 195.48,65.25 198.14,73.71 200.06,82.36 201.22,91.14 201.60,99.93"/>
    </edge>

    <junction id="n0" type="priority" x="200.00" y="100.00" incLanes="r7_0" intLanes=":n0_0_0" shape="203.20,99.86 200.00,100.00 203.20,100.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="170.71" y="170.71" incLanes="r0_0" intLanes=":n1_0_0" shape="173.07,172.87 170.71,170.71 172.87,173.07 172.97,172.97">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="100.00" y="200.00" incLanes="r1_0" intLanes=":n2_0_0" shape="100.14,203.20 100.00,200.00 99.86,203.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="29.29" y="170.71" incLanes="r2_0" intLanes=":n3_0_0" shape="27.13,173.07 29.29,170.71 26.93,172.87 27.03,172.97">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="0.00" y="100.00" incLanes="r3_0" intLanes=":n4_0_0" shape="-3.20,100.14 -0.00,100.00 -3.20,99.86">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="29.29" y="29.29" incLanes="r4_0" intLanes=":n5_0_0" shape="29.29,29.29 27.13,26.93 27.03,27.03 26.97,27.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="100.00" y="0.00" incLanes="r5_0" intLanes=":n6_0_0" shape="100.00,0.00 100.14,-3.20 99.86,-3.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n7" type="priority" x="170.71" y="29.29" incLanes="r6_0" intLanes=":n7_0_0" shape="170.71,29.29 173.07,27.13 172.97,27.03 172.92,26.97">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="r0" to="r1" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="r1" to="r2" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="r2" to="r3" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="r3" to="r4" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="r4" to="r5" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="r5" to="r6" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="r6" to="r7" fromLane="0" toLane="0" via=":n7_0_0" dir="s" state="M"/>
    <connection from="r7" to="r0" fromLane="0" toLane="0" via=":n0_0_0" dir="s" state="M"/>

    <connection from=":n0_0" to="r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="r5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="r6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="r7" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
