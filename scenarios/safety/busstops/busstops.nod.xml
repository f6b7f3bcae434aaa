<!-- A 3 x 3 grid of 200 m blocks; the centre and the four middle-of-side nodes have lights. -->
<nodes>
    <node id="n00" x="0" y="0" type="priority"/>
    <node id="n01" x="0" y="200" type="traffic_light"/>
    <node id="n02" x="0" y="400" type="priority"/>
    <node id="n10" x="200" y="0" type="traffic_light"/>
    <node id="n11" x="200" y="200" type="traffic_light"/>
    <node id="n12" x="200" y="400" type="traffic_light"/>
    <node id="n20" x="400" y="0" type="priority"/>
    <node id="n21" x="400" y="200" type="traffic_light"/>
    <node id="n22" x="400" y="400" type="priority"/>
</nodes>
