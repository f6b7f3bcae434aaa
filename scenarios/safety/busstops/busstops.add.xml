<!-- Three bus stops on the buses' loop (SUMO's tests/sumo/busStops shape: a stop with a
     lane and a stretch of it). -->
<additional>
    <busStop id="bs_west" lane="n00_n01_0" startPos="90" endPos="120"/>
    <busStop id="bs_north" lane="n02_n12_0" startPos="80" endPos="110"/>
    <busStop id="bs_east" lane="n12_n11_0" startPos="100" endPos="130"/>
</additional>
