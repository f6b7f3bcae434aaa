<!-- A single-lane roundabout of radius 30 m with four two-way arms of 270 m. -->
<nodes>
    <node id="r_e" x="30.00" y="0.00" type="priority"/>
    <node id="r_n" x="0.00" y="30.00" type="priority"/>
    <node id="r_w" x="-30.00" y="0.00" type="priority"/>
    <node id="r_s" x="-0.00" y="-30.00" type="priority"/>
    <node id="e" x="300" y="0"/>
    <node id="n" x="0" y="300"/>
    <node id="w" x="-300" y="0"/>
    <node id="s" x="0" y="-300"/>
</nodes>
