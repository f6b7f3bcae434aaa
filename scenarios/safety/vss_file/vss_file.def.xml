<!-- The steps of vss_file.add.xml's sign: 27.78 m/s at 0 s, 16.67 at 70 s, 30.56 at 170 s. -->
<vss>
    <step time="0" speed="27.78"/>
    <step time="70" speed="16.67"/>
    <step time="170" speed="30.56"/>
</vss>
