<!-- A 600 m single-lane ring of four edges (written by hand; built by netconvert in the test). -->
<nodes>
    <node id="n0" x="0" y="0"/>
    <node id="n1" x="150" y="0"/>
    <node id="n2" x="150" y="150"/>
    <node id="n3" x="0" y="150"/>
</nodes>
