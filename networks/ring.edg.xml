<?xml version="1.0" encoding="UTF-8"?>
<!-- Quarter circles counter-clockwise, 2 lanes: lane 0 for CAVs (custom1 only), lane 1 for
     general traffic. A route of several laps repeats the four edges. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="EN" from="E" to="N" priority="10" numLanes="2" speed="40.00"
          shape="200.00,0.00 199.04,19.60 196.16,39.02 191.39,58.06 184.78,76.54 176.38,94.28 166.29,111.11 154.60,126.88 141.42,141.42 126.88,154.60 111.11,166.29 94.28,176.38 76.54,184.78 58.06,191.39 39.02,196.16 19.60,199.04 0.00,200.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="NW" from="N" to="W" priority="10" numLanes="2" speed="40.00"
          shape="0.00,200.00 -19.60,199.04 -39.02,196.16 -58.06,191.39 -76.54,184.78 -94.28,176.38 -111.11,166.29 -126.88,154.60 -141.42,141.42 -154.60,126.88 -166.29,111.11 -176.38,94.28 -184.78,76.54 -191.39,58.06 -196.16,39.02 -199.04,19.60 -200.00,0.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="WS" from="W" to="S" priority="10" numLanes="2" speed="40.00"
          shape="-200.00,0.00 -199.04,-19.60 -196.16,-39.02 -191.39,-58.06 -184.78,-76.54 -176.38,-94.28 -166.29,-111.11 -154.60,-126.88 -141.42,-141.42 -126.88,-154.60 -111.11,-166.29 -94.28,-176.38 -76.54,-184.78 -58.06,-191.39 -39.02,-196.16 -19.60,-199.04 -0.00,-200.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="SE" from="S" to="E" priority="10" numLanes="2" speed="40.00"
          shape="-0.00,-200.00 19.60,-199.04 39.02,-196.16 58.06,-191.39 76.54,-184.78 94.28,-176.38 111.11,-166.29 126.88,-154.60 141.42,-141.42 154.60,-126.88 166.29,-111.11 176.38,-94.28 184.78,-76.54 191.39,-58.06 196.16,-39.02 199.04,-19.60 200.00,-0.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
</edges>
