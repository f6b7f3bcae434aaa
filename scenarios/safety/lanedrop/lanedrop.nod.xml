<!-- A three-lane road narrowing to two at m (the rightmost lane ends). -->
<nodes>
    <node id="w" x="0" y="0"/>
    <node id="m" x="1000" y="0" type="priority"/>
    <node id="e" x="1800" y="0"/>
</nodes>
