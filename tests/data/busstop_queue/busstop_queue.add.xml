<!-- Written by hand for tests/test_engine_stops.py: a 30 m bus stop on the shared highway's
     right lane, room for two 12 m buses (12 + 3 m minGap + 12 = 27 m). -->
<additional>
    <busStop id="bs" lane="hw_a_0" startPos="570" endPos="600"/>
</additional>
