<!-- 30 s green, 3 s yellow, 27 s red: the queue at j forms and discharges three times. -->
<tlLogics>
    <tlLogic id="j" type="static" programID="0" offset="40">
        <phase duration="30" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="27" state="rr"/>
    </tlLogic>
</tlLogics>
