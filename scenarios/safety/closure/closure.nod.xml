<!-- A three-lane road; a rerouter closes the two right lanes of the 400 m work zone b. -->
<nodes>
    <node id="w" x="0" y="0"/>
    <node id="m1" x="1000" y="0" type="priority"/>
    <node id="m2" x="1400" y="0" type="priority"/>
    <node id="e" x="2000" y="0"/>
</nodes>
