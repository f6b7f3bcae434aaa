<!-- The steps of the sign in vss.add.xml: 15 m/s from the start, 25 m/s from t = 60 s. -->
<vss>
    <step time="0" speed="15"/>
    <step time="60" speed="25"/>
</vss>
