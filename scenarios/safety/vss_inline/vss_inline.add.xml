<!-- As SUMO's docs and tests/sumo/trigger variable speed sign cases: the steps inline.
     33.33 -> 22.22 m/s at 60 s, 13.89 at 150 s, back to the lane's own limit (-1) at 240 s. -->
<additional>
    <variableSpeedSign id="vss" lanes="b_0 b_1">
        <step time="0" speed="33.33"/>
        <step time="60" speed="22.22"/>
        <step time="150" speed="13.89"/>
        <step time="240" speed="-1"/>
    </variableSpeedSign>
</additional>
