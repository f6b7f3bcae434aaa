<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T04:18:19.760822+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="junction.nod.xml"/>
        <edge-files value="junction.edg.xml"/>
        <connection-files value="junction.con.xml"/>
    </input>

    <output>
        <output-file value="junction.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,-300.00,300.00,300.00" origBoundary="-300.00,-300.00,300.00,300.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" allow="custom1" speed="6.51" length="9.03" shape="-4.80,10.40 -5.15,7.95 -6.20,6.20 -7.95,5.15 -10.40,4.80"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" allow="custom1" speed="40.00" length="20.80" shape="-4.80,10.40 -4.80,-10.40"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" allow="custom1" speed="10.10" length="23.22" shape="-4.80,10.40 -3.43,5.00 0.11,0.11 5.00,-3.43 10.40,-4.80"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="custom1" speed="8.00" length="14.19" shape="-1.60,10.40 -2.15,6.55 -3.80,3.80 -6.55,2.15 -10.40,1.60"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="custom1" speed="40.00" length="20.80" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" disallow="custom1" speed="9.02" length="18.33" shape="-1.60,10.40 -0.52,6.14 2.28,2.28 6.14,-0.52 10.40,-1.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" allow="custom1" speed="6.51" length="9.03" shape="10.40,4.80 7.95,5.15 6.20,6.20 5.15,7.95 4.80,10.40"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" allow="custom1" speed="40.00" length="20.80" shape="10.40,4.80 -10.40,4.80"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" allow="custom1" speed="10.10" length="5.43" shape="10.40,4.80 5.14,3.47"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="custom1" speed="8.00" length="4.07" shape="10.40,1.60 6.55,2.15 6.40,2.24"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="custom1" speed="40.00" length="20.80" shape="10.40,1.60 -10.40,1.60"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="custom1" speed="9.02" length="2.96" shape="10.40,1.60 7.53,0.87"/>
    </edge>
    <edge id=":C_24" function="internal">
        <lane id=":C_24_0" index="0" allow="custom1" speed="10.10" length="17.79" shape="5.14,3.47 5.00,3.43 0.11,-0.11 -3.43,-5.00 -4.80,-10.40"/>
    </edge>
    <edge id=":C_25" function="internal">
        <lane id=":C_25_0" index="0" disallow="custom1" speed="8.00" length="10.13" shape="6.40,2.24 3.80,3.80 2.15,6.55 1.60,10.40"/>
    </edge>
    <edge id=":C_26" function="internal">
        <lane id=":C_26_0" index="0" disallow="custom1" speed="9.02" length="15.37" shape="7.53,0.87 6.14,0.52 2.28,-2.28 -0.52,-6.14 -1.60,-10.40"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" allow="custom1" speed="6.51" length="9.03" shape="4.80,-10.40 5.15,-7.95 6.20,-6.20 7.95,-5.15 10.40,-4.80"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" allow="custom1" speed="40.00" length="20.80" shape="4.80,-10.40 4.80,10.40"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" allow="custom1" speed="10.10" length="23.22" shape="4.80,-10.40 3.43,-5.00 -0.11,-0.11 -5.00,3.43 -10.40,4.80"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="custom1" speed="8.00" length="14.19" shape="1.60,-10.40 2.15,-6.55 3.80,-3.80 6.55,-2.15 10.40,-1.60"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="custom1" speed="40.00" length="20.80" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="custom1" speed="9.02" length="18.33" shape="1.60,-10.40 0.52,-6.14 -2.28,-2.28 -6.14,0.52 -10.40,1.60"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" allow="custom1" speed="6.51" length="9.03" shape="-10.40,-4.80 -7.95,-5.15 -6.20,-6.20 -5.15,-7.95 -4.80,-10.40"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" allow="custom1" speed="40.00" length="20.80" shape="-10.40,-4.80 10.40,-4.80"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" allow="custom1" speed="10.10" length="5.43" shape="-10.40,-4.80 -5.14,-3.47"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" disallow="custom1" speed="8.00" length="4.07" shape="-10.40,-1.60 -6.55,-2.15 -6.40,-2.24"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" disallow="custom1" speed="40.00" length="20.80" shape="-10.40,-1.60 10.40,-1.60"/>
    </edge>
    <edge id=":C_23" function="internal">
        <lane id=":C_23_0" index="0" disallow="custom1" speed="9.02" length="2.96" shape="-10.40,-1.60 -7.53,-0.87"/>
    </edge>
    <edge id=":C_27" function="internal">
        <lane id=":C_27_0" index="0" allow="custom1" speed="10.10" length="17.79" shape="-5.14,-3.47 -5.00,-3.43 -0.11,0.11 3.43,5.00 4.80,10.40"/>
    </edge>
    <edge id=":C_28" function="internal">
        <lane id=":C_28_0" index="0" disallow="custom1" speed="8.00" length="10.13" shape="-6.40,-2.24 -3.80,-3.80 -2.15,-6.55 -1.60,-10.40"/>
    </edge>
    <edge id=":C_29" function="internal">
        <lane id=":C_29_0" index="0" disallow="custom1" speed="9.02" length="15.37" shape="-7.53,-0.87 -6.14,-0.52 -2.28,2.28 0.52,6.14 1.60,10.40"/>
    </edge>

    <edge id="CE" from="C" to="E" priority="10">
        <lane id="CE_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="10.40,-4.80 300.00,-4.80"/>
        <lane id="CE_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="10.40,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="CN" from="C" to="N" priority="5">
        <lane id="CN_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="4.80,10.40 4.80,300.00"/>
        <lane id="CN_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="1.60,10.40 1.60,300.00"/>
    </edge>
    <edge id="CS" from="C" to="S" priority="5">
        <lane id="CS_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="-4.80,-10.40 -4.80,-300.00"/>
        <lane id="CS_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="-1.60,-10.40 -1.60,-300.00"/>
    </edge>
    <edge id="CW" from="C" to="W" priority="10">
        <lane id="CW_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="-10.40,4.80 -300.00,4.80"/>
        <lane id="CW_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="-10.40,1.60 -300.00,1.60"/>
    </edge>
    <edge id="EC" from="E" to="C" priority="10">
        <lane id="EC_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="300.00,4.80 10.40,4.80"/>
        <lane id="EC_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="300.00,1.60 10.40,1.60"/>
    </edge>
    <edge id="NC" from="N" to="C" priority="5">
        <lane id="NC_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="-4.80,300.00 -4.80,10.40"/>
        <lane id="NC_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="-1.60,300.00 -1.60,10.40"/>
    </edge>
    <edge id="SC" from="S" to="C" priority="5">
        <lane id="SC_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="4.80,-300.00 4.80,-10.40"/>
        <lane id="SC_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="1.60,-300.00 1.60,-10.40"/>
    </edge>
    <edge id="WC" from="W" to="C" priority="10">
        <lane id="WC_0" index="0" allow="custom1" speed="40.00" length="289.60" shape="-300.00,-4.80 -10.40,-4.80"/>
        <lane id="WC_1" index="1" disallow="custom1" speed="40.00" length="289.60" shape="-300.00,-1.60 -10.40,-1.60"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="NC_0 NC_1 EC_0 EC_1 SC_0 SC_1 WC_0 WC_1" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_24_0 :C_25_0 :C_10_0 :C_26_0 :C_12_0 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_18_0 :C_19_0 :C_27_0 :C_28_0 :C_22_0 :C_29_0" shape="-6.40,10.40 6.40,10.40 6.84,8.18 7.40,7.40 8.18,6.84 9.18,6.51 10.40,6.40 10.40,-6.40 8.18,-6.84 7.40,-7.40 6.84,-8.18 6.51,-9.18 6.40,-10.40 -6.40,-10.40 -6.84,-8.18 -7.40,-7.40 -8.18,-6.84 -9.18,-6.51 -10.40,-6.40 -10.40,6.40 -8.18,6.84 -7.40,7.40 -6.84,8.18 -6.51,9.18">
        <request index="0"  response="000000000000000010000000" foes="000000000100000010000000" cont="0"/>
        <request index="1"  response="111111000000010110000000" foes="111111100100010110001000" cont="0"/>
        <request index="2"  response="110110011111110110010000" foes="110110011111110110011000" cont="0"/>
        <request index="3"  response="000000000000010010000110" foes="000000100100010010000110" cont="0"/>
        <request index="4"  response="111110000000110110000000" foes="111110100100110110000100" cont="0"/>
        <request index="5"  response="110100011010110110000000" foes="110100011010110110000000" cont="0"/>
        <request index="6"  response="000000000000000000000000" foes="000100000010000000000000" cont="0"/>
        <request index="7"  response="000000000000000000000000" foes="100100010110001000111111" cont="0"/>
        <request index="8"  response="011111000000010000000000" foes="011111110110011000110110" cont="1"/>
        <request index="9"  response="000000000000000110000000" foes="100100010010000110000000" cont="1"/>
        <request index="10" response="000000000000000000000000" foes="100100110110000100111110" cont="0"/>
        <request index="11" response="011010000000000000000000" foes="011010110110000000110100" cont="1"/>
        <request index="12" response="000010000000000000000000" foes="000010000000000000000100" cont="0"/>
        <request index="13" response="010110000000111111000000" foes="010110001000111111100100" cont="0"/>
        <request index="14" response="110110010000110110011011" foes="110110011000110110011111" cont="0"/>
        <request index="15" response="010010000110000000000000" foes="010010000110000000100100" cont="0"/>
        <request index="16" response="110110000000111110000000" foes="110110000100111110100100" cont="0"/>
        <request index="17" response="110110000000110100011010" foes="110110000000110100011010" cont="0"/>
        <request index="18" response="000000000000000000000000" foes="000000000000000100000010" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="001000111111100100010110" cont="0"/>
        <request index="20" response="010000000000011011000000" foes="011000110110011111110110" cont="1"/>
        <request index="21" response="000110000000000000000000" foes="000110000000100100010010" cont="1"/>
        <request index="22" response="000000000000000000000000" foes="000100111110100100110110" cont="0"/>
        <request index="23" response="000000000000011010000000" foes="000000110100011010110110" cont="1"/>
    </junction>
    <junction id="E" type="dead_end" x="300.00" y="0.00" incLanes="CE_0 CE_1" intLanes="" shape="300.00,0.00 300.00,-6.40 300.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="300.00" incLanes="CN_0 CN_1" intLanes="" shape="0.00,300.00 6.40,300.00 0.00,300.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-300.00" incLanes="CS_0 CS_1" intLanes="" shape="0.00,-300.00 -6.40,-300.00 0.00,-300.00"/>
    <junction id="W" type="dead_end" x="-300.00" y="0.00" incLanes="CW_0 CW_1" intLanes="" shape="-300.00,0.00 -300.00,6.40 -300.00,0.00"/>

    <junction id=":C_24_0" type="internal" x="5.14" y="3.47" incLanes=":C_8_0 :C_20_0 WC_0 WC_1" intLanes=":C_27_0 :C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_10_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_18_0 :C_19_0 :C_20_0 :C_21_0 :C_22_0"/>
    <junction id=":C_25_0" type="internal" x="6.40" y="2.24" incLanes=":C_9_0 EC_0" intLanes=":C_7_0 :C_8_0 :C_13_0 :C_16_0 :C_20_0 :C_23_0"/>
    <junction id=":C_26_0" type="internal" x="7.53" y="0.87" incLanes=":C_11_0 WC_0 WC_1" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_18_0 :C_19_0 :C_21_0 :C_22_0"/>
    <junction id=":C_27_0" type="internal" x="-5.14" y="-3.47" incLanes=":C_20_0 EC_0 EC_1" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_22_0"/>
    <junction id=":C_28_0" type="internal" x="-6.40" y="-2.24" incLanes=":C_21_0 WC_0" intLanes=":C_1_0 :C_4_0 :C_8_0 :C_11_0 :C_19_0 :C_20_0"/>
    <junction id=":C_29_0" type="internal" x="-7.53" y="-0.87" incLanes=":C_23_0 EC_0 EC_1" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_9_0 :C_10_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0"/>

    <connection from="EC" to="CN" fromLane="0" toLane="0" via=":C_6_0" dir="r" state="M"/>
    <connection from="EC" to="CW" fromLane="0" toLane="0" via=":C_7_0" dir="s" state="M"/>
    <connection from="EC" to="CS" fromLane="0" toLane="0" via=":C_8_0" dir="l" state="m"/>
    <connection from="EC" to="CN" fromLane="1" toLane="1" via=":C_9_0" dir="r" state="m"/>
    <connection from="EC" to="CW" fromLane="1" toLane="1" via=":C_10_0" dir="s" state="M"/>
    <connection from="EC" to="CS" fromLane="1" toLane="1" via=":C_11_0" dir="l" state="m"/>
    <connection from="NC" to="CW" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="m"/>
    <connection from="NC" to="CS" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="m"/>
    <connection from="NC" to="CE" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="m"/>
    <connection from="NC" to="CW" fromLane="1" toLane="1" via=":C_3_0" dir="r" state="m"/>
    <connection from="NC" to="CS" fromLane="1" toLane="1" via=":C_4_0" dir="s" state="m"/>
    <connection from="NC" to="CE" fromLane="1" toLane="1" via=":C_5_0" dir="l" state="m"/>
    <connection from="SC" to="CE" fromLane="0" toLane="0" via=":C_12_0" dir="r" state="m"/>
    <connection from="SC" to="CN" fromLane="0" toLane="0" via=":C_13_0" dir="s" state="m"/>
    <connection from="SC" to="CW" fromLane="0" toLane="0" via=":C_14_0" dir="l" state="m"/>
    <connection from="SC" to="CE" fromLane="1" toLane="1" via=":C_15_0" dir="r" state="m"/>
    <connection from="SC" to="CN" fromLane="1" toLane="1" via=":C_16_0" dir="s" state="m"/>
    <connection from="SC" to="CW" fromLane="1" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from="WC" to="CS" fromLane="0" toLane="0" via=":C_18_0" dir="r" state="M"/>
    <connection from="WC" to="CE" fromLane="0" toLane="0" via=":C_19_0" dir="s" state="M"/>
    <connection from="WC" to="CN" fromLane="0" toLane="0" via=":C_20_0" dir="l" state="m"/>
    <connection from="WC" to="CS" fromLane="1" toLane="1" via=":C_21_0" dir="r" state="m"/>
    <connection from="WC" to="CE" fromLane="1" toLane="1" via=":C_22_0" dir="s" state="M"/>
    <connection from="WC" to="CN" fromLane="1" toLane="1" via=":C_23_0" dir="l" state="m"/>

    <connection from=":C_0" to="CW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="CS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="CE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="CW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_4" to="CS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_5" to="CE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_6" to="CN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="CW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_8" to="CS" fromLane="0" toLane="0" via=":C_24_0" dir="l" state="m"/>
    <connection from=":C_24" to="CS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_9" to="CN" fromLane="0" toLane="1" via=":C_25_0" dir="r" state="m"/>
    <connection from=":C_25" to="CN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_10" to="CW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="CS" fromLane="0" toLane="1" via=":C_26_0" dir="l" state="m"/>
    <connection from=":C_26" to="CS" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_12" to="CE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_13" to="CN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_14" to="CW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_15" to="CE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_16" to="CN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_17" to="CW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_18" to="CS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_19" to="CE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_20" to="CN" fromLane="0" toLane="0" via=":C_27_0" dir="l" state="m"/>
    <connection from=":C_27" to="CN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_21" to="CS" fromLane="0" toLane="1" via=":C_28_0" dir="r" state="m"/>
    <connection from=":C_28" to="CS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_22" to="CE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_23" to="CN" fromLane="0" toLane="1" via=":C_29_0" dir="l" state="m"/>
    <connection from=":C_29" to="CN" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
