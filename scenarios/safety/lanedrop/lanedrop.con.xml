<!-- a_0 has no successor: its vehicles must change lanes before m. -->
<connections>
    <connection from="a" to="b" fromLane="1" toLane="0"/>
    <connection from="a" to="b" fromLane="2" toLane="1"/>
</connections>
