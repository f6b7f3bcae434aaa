<?xml version="1.0" encoding="UTF-8"?>
<!-- A four-arm priority junction, arms of 300 m, for measures through a junction: a vehicle
     turning drives a curved internal lane. Internal links kept. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="W" x="-300.00" y="0.00" type="priority"/>
    <node id="E" x="300.00" y="0.00" type="priority"/>
    <node id="N" x="0.00" y="300.00" type="priority"/>
    <node id="S" x="0.00" y="-300.00" type="priority"/>
</nodes>
