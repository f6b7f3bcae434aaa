<edges>
    <edge id="hw_a" from="hw_start" to="hw_mid" numLanes="3" speed="33.33"/>
    <edge id="hw_b" from="hw_mid" to="hw_end" numLanes="3" speed="33.33"/>
</edges>
