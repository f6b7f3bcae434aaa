<!-- Written by hand for tests/test_engine_limits.py: 108 km/h, then a 72 km/h zone. -->
<edges>
    <edge id="fast" from="s" to="m" numLanes="2" speed="30.0"/>
    <edge id="slow" from="m" to="e" numLanes="2" speed="20.0"/>
</edges>
