<!-- Written by hand for tests/test_engine_dynamic.py: a 1 km edge, a 50 m edge outside the
     controlled lanes, and a 1 km edge; one lane, 30 m/s. -->
<nodes>
    <node id="a" x="0" y="0" type="priority"/>
    <node id="m1" x="1000" y="0" type="priority"/>
    <node id="m2" x="1050" y="0" type="priority"/>
    <node id="b" x="2050" y="0" type="priority"/>
</nodes>
