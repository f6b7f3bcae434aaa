<?xml version="1.0" encoding="UTF-8"?>
<!-- A ring of radius 200 m (about 1257 m round) in four quarter-circle edges, for measures on a
     curved road: x is not the distance along the road there. Internal links kept. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="E" x="200.00" y="0.00" type="priority"/>
    <node id="N" x="0.00" y="200.00" type="priority"/>
    <node id="W" x="-200.00" y="0.00" type="priority"/>
    <node id="S" x="-0.00" y="-200.00" type="priority"/>
</nodes>
