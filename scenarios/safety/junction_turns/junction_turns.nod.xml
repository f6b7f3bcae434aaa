<!-- A four-arm priority junction (no light): a two-lane main road east-west, a one-lane
     minor road north-south that yields; 300 m arms. -->
<nodes>
    <node id="c" x="0" y="0" type="priority"/>
    <node id="w" x="-300" y="0"/>
    <node id="e" x="300" y="0"/>
    <node id="n" x="0" y="300"/>
    <node id="s" x="0" y="-300"/>
</nodes>
