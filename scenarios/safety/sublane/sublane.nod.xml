<!-- A two-lane urban road with a signalised stop line at j (SUMO's sublane tests: cars and
     two-wheelers sharing lanes at a lateral resolution of 0.8 m). -->
<nodes>
    <node id="w" x="0" y="0"/>
    <node id="j" x="500" y="0" type="traffic_light"/>
    <node id="e" x="900" y="0"/>
</nodes>
