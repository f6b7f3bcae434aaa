<!-- An arterial with two signalised crossings 400 m apart (j1, j2), each with a side street. -->
<nodes>
    <node id="w" x="0" y="0"/>
    <node id="j1" x="400" y="0" type="traffic_light"/>
    <node id="j2" x="800" y="0" type="traffic_light"/>
    <node id="e" x="1300" y="0"/>
    <node id="n1" x="400" y="200"/>
    <node id="s1" x="400" y="-200"/>
    <node id="n2" x="800" y="200"/>
    <node id="s2" x="800" y="-200"/>
</nodes>
