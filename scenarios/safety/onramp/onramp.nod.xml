<!-- An on-ramp onto a two-lane motorway: the ramp becomes a 250 m acceleration lane that
     ends at m2 (as SUMO's tests/sumo on-ramp networks and netconvert's ramps.guess build it). -->
<nodes>
    <node id="w" x="0" y="0"/>
    <node id="m1" x="1000" y="0" type="priority"/>
    <node id="m2" x="1250" y="0" type="priority"/>
    <node id="e" x="2250" y="0"/>
    <node id="r" x="500" y="-15"/>
</nodes>
