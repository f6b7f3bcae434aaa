<!-- A two-lane motorway of 2.5 km with a 2 % climb on its middle kilometre. -->
<nodes>
    <node id="w" x="0" y="0" z="0"/>
    <node id="m1" x="750" y="0" z="0"/>
    <node id="m2" x="1750" y="0" z="20"/>
    <node id="e" x="2500" y="0" z="20"/>
</nodes>
