<!-- As SUMO's tests/sumo/rerouter closingLaneReroute cases: lanes b_0 and b_1 are closed to
     all traffic from t = 30 s, so vehicles on a must move to the left lane before b. -->
<additional>
    <rerouter id="works" edges="a">
        <interval begin="30" end="1000">
            <closingLaneReroute id="b_0" disallow="all"/>
            <closingLaneReroute id="b_1" disallow="all"/>
        </interval>
    </rerouter>
</additional>
