<!-- An on-ramp merge: the ramp and the motorway meet at b; lane 0 of merge ends at c. -->
<nodes>
  <node id="a" x="0" y="0"/>
  <node id="b" x="600" y="0"/>
  <node id="c" x="850" y="0"/>
  <node id="d" x="2000" y="0"/>
  <node id="r" x="100" y="-150"/>
</nodes>
