<!-- A 3 km three-lane road in two edges, every lane shared by all vehicle classes:
     the dynamic-demand examples and tests (CAVs and human drivers together). -->
<nodes>
    <node id="hw_start" x="0" y="0"/>
    <node id="hw_mid" x="1500" y="0"/>
    <node id="hw_end" x="3000" y="0"/>
</nodes>
