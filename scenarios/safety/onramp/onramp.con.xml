<!-- acc_0 (the acceleration lane) has no successor: a vehicle on it must change to acc_1. -->
<connections>
    <connection from="ramp" to="acc" fromLane="0" toLane="0"/>
    <connection from="hw_in" to="acc" fromLane="0" toLane="1"/>
    <connection from="hw_in" to="acc" fromLane="1" toLane="2"/>
    <connection from="acc" to="hw_out" fromLane="1" toLane="0"/>
    <connection from="acc" to="hw_out" fromLane="2" toLane="1"/>
</connections>
