<!-- Coordinated fixed-time programs: a 60 s cycle, 33 s green for the arterial; j2 runs 29 s
     behind j1 (400 m at 13.89 m/s), a green wave eastbound. -->
<tlLogics>
    <tlLogic id="j1" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="21" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j2" type="static" programID="0" offset="29">
        <phase duration="33" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="21" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
</tlLogics>
