<!-- A three-lane motorway; the middle edge b carries a variable speed sign. -->
<nodes>
    <node id="w" x="0" y="0"/>
    <node id="m1" x="800" y="0" type="priority"/>
    <node id="m2" x="1800" y="0" type="priority"/>
    <node id="e" x="2300" y="0"/>
</nodes>
