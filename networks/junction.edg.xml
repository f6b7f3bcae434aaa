<?xml version="1.0" encoding="UTF-8"?>
<!-- In and out edge per arm (WC = from W into the centre, CW = out to W), 2 lanes each: lane 0
     for CAVs (custom1 only), lane 1 for general traffic; W-E has priority. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WC" from="W" to="C" priority="10" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="CW" from="C" to="W" priority="10" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="EC" from="E" to="C" priority="10" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="CE" from="C" to="E" priority="10" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="NC" from="N" to="C" priority="5" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="CN" from="C" to="N" priority="5" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="SC" from="S" to="C" priority="5" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
    <edge id="CS" from="C" to="S" priority="5" numLanes="2" speed="40.00">
        <lane index="0" allow="custom1"/>
        <lane index="1" disallow="custom1"/>
    </edge>
</edges>
