<nodes>
    <node id="s" x="0" y="0"/>
    <node id="m" x="1200" y="0"/>
    <node id="e" x="3000" y="0"/>
</nodes>
