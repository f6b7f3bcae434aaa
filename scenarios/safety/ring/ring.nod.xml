<!-- A closed single-lane ring of 628 m (eight 45-degree arcs, radius 100 m). -->
<nodes>
    <node id="n0" x="100.00" y="0.00"/>
    <node id="n1" x="70.71" y="70.71"/>
    <node id="n2" x="0.00" y="100.00"/>
    <node id="n3" x="-70.71" y="70.71"/>
    <node id="n4" x="-100.00" y="0.00"/>
    <node id="n5" x="-70.71" y="-70.71"/>
    <node id="n6" x="-0.00" y="-100.00"/>
    <node id="n7" x="70.71" y="-70.71"/>
</nodes>
