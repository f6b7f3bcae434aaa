<!-- Written by hand for tests/test_engine_user_files.py: a variable speed sign on hw_b
     whose steps are in an external file (SUMO reads it relative to this file's folder),
     and an E1 detector of the user's (an output, redirected into the run folder). -->
<additional>
    <variableSpeedSign id="vss" lanes="hw_b_0 hw_b_1 hw_b_2" file="defs/vss.def.xml"/>
    <inductionLoop id="loop_b" lane="hw_b_0" pos="1000" period="10" file="loop_b.xml"/>
</additional>
