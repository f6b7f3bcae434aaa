<?xml version="1.0" encoding="UTF-8"?>
<!-- Every movement keeps its lane: lane 0 (CAVs) to lane 0, lane 1 to lane 1, so a CAV can go
     straight or turn either way on its own lane. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="WC" to="CE" fromLane="0" toLane="0"/>
    <connection from="WC" to="CE" fromLane="1" toLane="1"/>
    <connection from="WC" to="CN" fromLane="0" toLane="0"/>
    <connection from="WC" to="CN" fromLane="1" toLane="1"/>
    <connection from="WC" to="CS" fromLane="0" toLane="0"/>
    <connection from="WC" to="CS" fromLane="1" toLane="1"/>
    <connection from="EC" to="CW" fromLane="0" toLane="0"/>
    <connection from="EC" to="CW" fromLane="1" toLane="1"/>
    <connection from="EC" to="CN" fromLane="0" toLane="0"/>
    <connection from="EC" to="CN" fromLane="1" toLane="1"/>
    <connection from="EC" to="CS" fromLane="0" toLane="0"/>
    <connection from="EC" to="CS" fromLane="1" toLane="1"/>
    <connection from="NC" to="CW" fromLane="0" toLane="0"/>
    <connection from="NC" to="CW" fromLane="1" toLane="1"/>
    <connection from="NC" to="CE" fromLane="0" toLane="0"/>
    <connection from="NC" to="CE" fromLane="1" toLane="1"/>
    <connection from="NC" to="CS" fromLane="0" toLane="0"/>
    <connection from="NC" to="CS" fromLane="1" toLane="1"/>
    <connection from="SC" to="CW" fromLane="0" toLane="0"/>
    <connection from="SC" to="CW" fromLane="1" toLane="1"/>
    <connection from="SC" to="CE" fromLane="0" toLane="0"/>
    <connection from="SC" to="CE" fromLane="1" toLane="1"/>
    <connection from="SC" to="CN" fromLane="0" toLane="0"/>
    <connection from="SC" to="CN" fromLane="1" toLane="1"/>
</connections>
