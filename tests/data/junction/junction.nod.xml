<!-- A four-arm priority junction, 250 m arms (written by hand; built by netconvert in the test). -->
<nodes>
    <node id="c" x="0" y="0" type="priority"/>
    <node id="s" x="0" y="-250"/>
    <node id="n" x="0" y="250"/>
    <node id="e" x="250" y="0"/>
    <node id="w" x="-250" y="0"/>
</nodes>
