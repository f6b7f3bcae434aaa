<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:40:35.703973+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="busstops.nod.xml"/>
        <edge-files value="busstops.edg.xml"/>
    </input>

    <output>
        <output-file value="busstops.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="0.00,0.00,400.00,400.00" projParameter="!"/>

    <edge id=":n00_0" function="internal">
        <lane id=":n00_0_0" index="0" speed="6.08" length="7.74" shape="-1.60,3.20 -1.30,1.10 -0.40,-0.40 1.10,-1.30 3.20,-1.60"/>
    </edge>
    <edge id=":n00_1" function="internal">
        <lane id=":n00_1_0" index="0" speed="3.90" length="2.58" shape="3.20,1.60 2.50,1.70 2.00,2.00 1.70,2.50 1.60,3.20"/>
    </edge>
    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,207.20 -1.60,192.80"/>
    </edge>
    <edge id=":n01_1" function="internal">
        <lane id=":n01_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,207.20 -1.05,203.35 -0.96,203.20"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,203.20 0.60,200.60 3.35,198.95 7.20,198.40"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" speed="6.51" length="9.03" shape="7.20,201.60 4.75,201.95 3.00,203.00 1.95,204.75 1.60,207.20"/>
    </edge>
    <edge id=":n01_3" function="internal">
        <lane id=":n01_3_0" index="0" speed="8.00" length="14.19" shape="7.20,201.60 3.35,201.05 0.60,199.40 -1.05,196.65 -1.60,192.80"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" speed="6.51" length="9.03" shape="1.60,192.80 1.95,195.25 3.00,197.00 4.75,198.05 7.20,198.40"/>
    </edge>
    <edge id=":n01_5" function="internal">
        <lane id=":n01_5_0" index="0" speed="13.89" length="14.40" shape="1.60,192.80 1.60,207.20"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" speed="6.08" length="7.74" shape="3.20,401.60 1.10,401.30 -0.40,400.40 -1.30,398.90 -1.60,396.80"/>
    </edge>
    <edge id=":n02_1" function="internal">
        <lane id=":n02_1_0" index="0" speed="3.90" length="2.58" shape="1.60,396.80 1.70,397.50 2.00,398.00 2.50,398.30 3.20,398.40"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" speed="6.51" length="9.03" shape="198.40,7.20 198.05,4.75 197.00,3.00 195.25,1.95 192.80,1.60"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" speed="8.00" length="14.19" shape="198.40,7.20 198.95,3.35 200.60,0.60 203.35,-1.05 207.20,-1.60"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" speed="6.51" length="9.03" shape="207.20,1.60 204.75,1.95 203.00,3.00 201.95,4.75 201.60,7.20"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" speed="13.89" length="14.40" shape="207.20,1.60 192.80,1.60"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" speed="13.89" length="14.40" shape="192.80,-1.60 207.20,-1.60"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" speed="8.00" length="4.07" shape="192.80,-1.60 196.65,-1.05 196.80,-0.96"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" speed="8.00" length="10.13" shape="196.80,-0.96 199.40,0.60 201.05,3.35 201.60,7.20"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" speed="6.51" length="9.03" shape="198.40,207.20 198.05,204.75 197.00,203.00 195.25,201.95 192.80,201.60"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" speed="13.89" length="14.40" shape="198.40,207.20 198.40,192.80"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" speed="8.00" length="4.07" shape="198.40,207.20 198.95,203.35 199.04,203.20"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" speed="8.00" length="10.13" shape="199.04,203.20 200.60,200.60 203.35,198.95 207.20,198.40"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" speed="6.51" length="9.03" shape="207.20,201.60 204.75,201.95 203.00,203.00 201.95,204.75 201.60,207.20"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" speed="13.89" length="14.40" shape="207.20,201.60 192.80,201.60"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" speed="8.00" length="4.07" shape="207.20,201.60 203.35,201.05 203.20,200.96"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" speed="8.00" length="10.13" shape="203.20,200.96 200.60,199.40 198.95,196.65 198.40,192.80"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" speed="6.51" length="9.03" shape="201.60,192.80 201.95,195.25 203.00,197.00 204.75,198.05 207.20,198.40"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" speed="13.89" length="14.40" shape="201.60,192.80 201.60,207.20"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" speed="8.00" length="4.07" shape="201.60,192.80 201.05,196.65 200.96,196.80"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" speed="8.00" length="10.13" shape="200.96,196.80 199.40,199.40 196.65,201.05 192.80,201.60"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" speed="6.51" length="9.03" shape="192.80,198.40 195.25,198.05 197.00,197.00 198.05,195.25 198.40,192.80"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" speed="13.89" length="14.40" shape="192.80,198.40 207.20,198.40"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" speed="8.00" length="4.07" shape="192.80,198.40 196.65,198.95 196.80,199.04"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" speed="8.00" length="10.13" shape="196.80,199.04 199.40,200.60 201.05,203.35 201.60,207.20"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" speed="13.89" length="14.40" shape="207.20,401.60 192.80,401.60"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" speed="8.00" length="4.07" shape="207.20,401.60 203.35,401.05 203.20,400.96"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" speed="8.00" length="10.13" shape="203.20,400.96 200.60,399.40 198.95,396.65 198.40,392.80"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" speed="6.51" length="9.03" shape="201.60,392.80 201.95,395.25 203.00,397.00 204.75,398.05 207.20,398.40"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" speed="8.00" length="14.19" shape="201.60,392.80 201.05,396.65 199.40,399.40 196.65,401.05 192.80,401.60"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" speed="6.51" length="9.03" shape="192.80,398.40 195.25,398.05 197.00,397.00 198.05,395.25 198.40,392.80"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" speed="13.89" length="14.40" shape="192.80,398.40 207.20,398.40"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" speed="3.90" length="2.58" shape="398.40,3.20 398.30,2.50 398.00,2.00 397.50,1.70 396.80,1.60"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" speed="6.08" length="7.74" shape="396.80,-1.60 398.90,-1.30 400.40,-0.40 401.30,1.10 401.60,3.20"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" speed="6.51" length="9.03" shape="398.40,207.20 398.05,204.75 397.00,203.00 395.25,201.95 392.80,201.60"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" speed="13.89" length="14.40" shape="398.40,207.20 398.40,192.80"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" speed="13.89" length="14.40" shape="401.60,192.80 401.60,207.20"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" speed="8.00" length="4.07" shape="401.60,192.80 401.05,196.65 400.96,196.80"/>
    </edge>
    <edge id=":n21_6" function="internal">
        <lane id=":n21_6_0" index="0" speed="8.00" length="10.13" shape="400.96,196.80 399.40,199.40 396.65,201.05 392.80,201.60"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" speed="6.51" length="9.03" shape="392.80,198.40 395.25,198.05 397.00,197.00 398.05,195.25 398.40,192.80"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" speed="8.00" length="14.19" shape="392.80,198.40 396.65,198.95 399.40,200.60 401.05,203.35 401.60,207.20"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" speed="6.08" length="7.74" shape="401.60,396.80 401.30,398.90 400.40,400.40 398.90,401.30 396.80,401.60"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" speed="3.90" length="2.58" shape="396.80,398.40 397.50,398.30 398.00,398.00 398.30,397.50 398.40,396.80"/>
    </edge>

    <edge id="n00_n01" from="n00" to="n01" priority="-1">
        <lane id="n00_n01_0" index="0" speed="13.89" length="189.60" shape="1.60,3.20 1.60,192.80"/>
    </edge>
    <edge id="n00_n10" from="n00" to="n10" priority="-1">
        <lane id="n00_n10_0" index="0" speed="13.89" length="189.60" shape="3.20,-1.60 192.80,-1.60"/>
    </edge>
    <edge id="n01_n00" from="n01" to="n00" priority="-1">
        <lane id="n01_n00_0" index="0" speed="13.89" length="189.60" shape="-1.60,192.80 -1.60,3.20"/>
    </edge>
    <edge id="n01_n02" from="n01" to="n02" priority="-1">
        <lane id="n01_n02_0" index="0" speed="13.89" length="189.60" shape="1.60,207.20 1.60,396.80"/>
    </edge>
    <edge id="n01_n11" from="n01" to="n11" priority="-1">
        <lane id="n01_n11_0" index="0" speed="13.89" length="185.60" shape="7.20,198.40 192.80,198.40"/>
    </edge>
    <edge id="n02_n01" from="n02" to="n01" priority="-1">
        <lane id="n02_n01_0" index="0" speed="13.89" length="189.60" shape="-1.60,396.80 -1.60,207.20"/>
    </edge>
    <edge id="n02_n12" from="n02" to="n12" priority="-1">
        <lane id="n02_n12_0" index="0" speed="13.89" length="189.60" shape="3.20,398.40 192.80,398.40"/>
    </edge>
    <edge id="n10_n00" from="n10" to="n00" priority="-1">
        <lane id="n10_n00_0" index="0" speed="13.89" length="189.60" shape="192.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="n10_n11" from="n10" to="n11" priority="-1">
        <lane id="n10_n11_0" index="0" speed="13.89" length="185.60" shape="201.60,7.20 201.60,192.80"/>
    </edge>
    <edge id="n10_n20" from="n10" to="n20" priority="-1">
        <lane id="n10_n20_0" index="0" speed="13.89" length="189.60" shape="207.20,-1.60 396.80,-1.60"/>
    </edge>
    <edge id="n11_n01" from="n11" to="n01" priority="-1">
        <lane id="n11_n01_0" index="0" speed="13.89" length="185.60" shape="192.80,201.60 7.20,201.60"/>
    </edge>
    <edge id="n11_n10" from="n11" to="n10" priority="-1">
        <lane id="n11_n10_0" index="0" speed="13.89" length="185.60" shape="198.40,192.80 198.40,7.20"/>
    </edge>
    <edge id="n11_n12" from="n11" to="n12" priority="-1">
        <lane id="n11_n12_0" index="0" speed="13.89" length="185.60" shape="201.60,207.20 201.60,392.80"/>
    </edge>
    <edge id="n11_n21" from="n11" to="n21" priority="-1">
        <lane id="n11_n21_0" index="0" speed="13.89" length="185.60" shape="207.20,198.40 392.80,198.40"/>
    </edge>
    <edge id="n12_n02" from="n12" to="n02" priority="-1">
        <lane id="n12_n02_0" index="0" speed="13.89" length="189.60" shape="192.80,401.60 3.20,401.60"/>
    </edge>
    <edge id="n12_n11" from="n12" to="n11" priority="-1">
        <lane id="n12_n11_0" index="0" speed="13.89" length="185.60" shape="198.40,392.80 198.40,207.20"/>
    </edge>
    <edge id="n12_n22" from="n12" to="n22" priority="-1">
        <lane id="n12_n22_0" index="0" speed="13.89" length="189.60" shape="207.20,398.40 396.80,398.40"/>
    </edge>
    <edge id="n20_n10" from="n20" to="n10" priority="-1">
        <lane id="n20_n10_0" index="0" speed="13.89" length="189.60" shape="396.80,1.60 207.20,1.60"/>
    </edge>
    <edge id="n20_n21" from="n20" to="n21" priority="-1">
        <lane id="n20_n21_0" index="0" speed="13.89" length="189.60" shape="401.60,3.20 401.60,192.80"/>
    </edge>
    <edge id="n21_n11" from="n21" to="n11" priority="-1">
        <lane id="n21_n11_0" index="0" speed="13.89" length="185.60" shape="392.80,201.60 207.20,201.60"/>
    </edge>
    <edge id="n21_n20" from="n21" to="n20" priority="-1">
        <lane id="n21_n20_0" index="0" speed="13.89" length="189.60" shape="398.40,192.80 398.40,3.20"/>
    </edge>
    <edge id="n21_n22" from="n21" to="n22" priority="-1">
        <lane id="n21_n22_0" index="0" speed="13.89" length="189.60" shape="401.60,207.20 401.60,396.80"/>
    </edge>
    <edge id="n22_n12" from="n22" to="n12" priority="-1">
        <lane id="n22_n12_0" index="0" speed="13.89" length="189.60" shape="396.80,401.60 207.20,401.60"/>
    </edge>
    <edge id="n22_n21" from="n22" to="n21" priority="-1">
        <lane id="n22_n21_0" index="0" speed="13.89" length="189.60" shape="398.40,396.80 398.40,207.20"/>
    </edge>

    <tlLogic id="n01" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="n10" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGGGg"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="n12" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrr"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>

    <junction id="n00" type="priority" x="0.00" y="0.00" incLanes="n01_n00_0 n10_n00_0" intLanes=":n00_0_0 :n00_1_0" shape="-3.20,3.20 3.20,3.20 3.20,-3.20 -0.36,-2.49 -1.60,-1.60 -2.49,-0.36 -3.02,1.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n01" type="traffic_light" x="0.00" y="200.00" incLanes="n02_n01_0 n11_n01_0 n00_n01_0" intLanes=":n01_0_0 :n01_6_0 :n01_2_0 :n01_3_0 :n01_4_0 :n01_5_0" shape="-3.20,207.20 3.20,207.20 3.64,204.98 4.20,204.20 4.98,203.64 5.98,203.31 7.20,203.20 7.20,196.80 4.98,196.36 4.20,195.80 3.64,195.02 3.31,194.02 3.20,192.80 -3.20,192.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n02" type="priority" x="0.00" y="400.00" incLanes="n12_n02_0 n01_n02_0" intLanes=":n02_0_0 :n02_1_0" shape="3.20,403.20 3.20,396.80 -3.20,396.80 -2.49,400.36 -1.60,401.60 -0.36,402.49 1.24,403.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n10" type="traffic_light" x="200.00" y="0.00" incLanes="n11_n10_0 n20_n10_0 n00_n10_0" intLanes=":n10_0_0 :n10_1_0 :n10_2_0 :n10_3_0 :n10_4_0 :n10_6_0" shape="196.80,7.20 203.20,7.20 203.64,4.98 204.20,4.20 204.98,3.64 205.98,3.31 207.20,3.20 207.20,-3.20 192.80,-3.20 192.80,3.20 195.02,3.64 195.80,4.20 196.36,4.98 196.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="n11" type="traffic_light" x="200.00" y="200.00" incLanes="n12_n11_0 n21_n11_0 n10_n11_0 n01_n11_0" intLanes=":n11_0_0 :n11_1_0 :n11_12_0 :n11_3_0 :n11_4_0 :n11_13_0 :n11_6_0 :n11_7_0 :n11_14_0 :n11_9_0 :n11_10_0 :n11_15_0" shape="196.80,207.20 203.20,207.20 203.64,204.98 204.20,204.20 204.98,203.64 205.98,203.31 207.20,203.20 207.20,196.80 204.98,196.36 204.20,195.80 203.64,195.02 203.31,194.02 203.20,192.80 196.80,192.80 196.36,195.02 195.80,195.80 195.02,196.36 194.02,196.69 192.80,196.80 192.80,203.20 195.02,203.64 195.80,204.20 196.36,204.98 196.69,205.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="n12" type="traffic_light" x="200.00" y="400.00" incLanes="n22_n12_0 n11_n12_0 n02_n12_0" intLanes=":n12_0_0 :n12_6_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_5_0" shape="207.20,403.20 207.20,396.80 204.98,396.36 204.20,395.80 203.64,395.02 203.31,394.02 203.20,392.80 196.80,392.80 196.36,395.02 195.80,395.80 195.02,396.36 194.02,396.69 192.80,396.80 192.80,403.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n20" type="priority" x="400.00" y="0.00" incLanes="n21_n20_0 n10_n20_0" intLanes=":n20_0_0 :n20_1_0" shape="396.80,3.20 403.20,3.20 402.49,-0.36 401.60,-1.60 400.36,-2.49 398.76,-3.02 396.80,-3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n21" type="traffic_light" x="400.00" y="200.00" incLanes="n22_n21_0 n20_n21_0 n11_n21_0" intLanes=":n21_0_0 :n21_1_0 :n21_2_0 :n21_6_0 :n21_4_0 :n21_5_0" shape="396.80,207.20 403.20,207.20 403.20,192.80 396.80,192.80 396.36,195.02 395.80,195.80 395.02,196.36 394.02,196.69 392.80,196.80 392.80,203.20 395.02,203.64 395.80,204.20 396.36,204.98 396.69,205.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n22" type="priority" x="400.00" y="400.00" incLanes="n21_n22_0 n12_n22_0" intLanes=":n22_0_0 :n22_1_0" shape="403.20,396.80 396.80,396.80 396.80,403.20 400.36,402.49 401.60,401.60 402.49,400.36 403.02,398.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":n01_6_0" type="internal" x="-0.96" y="203.20" incLanes=":n01_1_0 n00_n01_0" intLanes=":n01_3_0 :n01_4_0 :n01_5_0"/>
    <junction id=":n10_6_0" type="internal" x="196.80" y="-0.96" incLanes=":n10_5_0 n20_n10_0" intLanes=":n10_1_0 :n10_2_0 :n10_3_0"/>
    <junction id=":n11_12_0" type="internal" x="199.04" y="203.20" incLanes=":n11_2_0 n10_n11_0" intLanes=":n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_10_0 :n11_11_0"/>
    <junction id=":n11_13_0" type="internal" x="203.20" y="200.96" incLanes=":n11_5_0 n01_n11_0" intLanes=":n11_1_0 :n11_2_0 :n11_7_0 :n11_8_0 :n11_9_0 :n11_10_0"/>
    <junction id=":n11_14_0" type="internal" x="200.96" y="196.80" incLanes=":n11_8_0 n12_n11_0" intLanes=":n11_0_0 :n11_1_0 :n11_4_0 :n11_5_0 :n11_10_0 :n11_11_0"/>
    <junction id=":n11_15_0" type="internal" x="196.80" y="199.04" incLanes=":n11_11_0 n21_n11_0" intLanes=":n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_7_0 :n11_8_0"/>
    <junction id=":n12_6_0" type="internal" x="203.20" y="400.96" incLanes=":n12_1_0 n02_n12_0" intLanes=":n12_3_0 :n12_4_0 :n12_5_0"/>
    <junction id=":n21_6_0" type="internal" x="400.96" y="196.80" incLanes=":n21_3_0 n22_n21_0" intLanes=":n21_0_0 :n21_1_0 :n21_5_0"/>

    <connection from="n00_n01" to="n01_n11" fromLane="0" toLane="0" via=":n01_4_0" tl="n01" linkIndex="4" dir="r" state="O"/>
    <connection from="n00_n01" to="n01_n02" fromLane="0" toLane="0" via=":n01_5_0" tl="n01" linkIndex="5" dir="s" state="O"/>
    <connection from="n00_n10" to="n10_n20" fromLane="0" toLane="0" via=":n10_4_0" tl="n10" linkIndex="4" dir="s" state="O"/>
    <connection from="n00_n10" to="n10_n11" fromLane="0" toLane="0" via=":n10_5_0" tl="n10" linkIndex="5" dir="l" state="o"/>
    <connection from="n01_n00" to="n00_n10" fromLane="0" toLane="0" via=":n00_0_0" dir="l" state="M"/>
    <connection from="n01_n02" to="n02_n12" fromLane="0" toLane="0" via=":n02_1_0" dir="r" state="M"/>
    <connection from="n01_n11" to="n11_n10" fromLane="0" toLane="0" via=":n11_9_0" tl="n11" linkIndex="9" dir="r" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="0" toLane="0" via=":n11_10_0" tl="n11" linkIndex="10" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n12" fromLane="0" toLane="0" via=":n11_11_0" tl="n11" linkIndex="11" dir="l" state="o"/>
    <connection from="n02_n01" to="n01_n00" fromLane="0" toLane="0" via=":n01_0_0" tl="n01" linkIndex="0" dir="s" state="O"/>
    <connection from="n02_n01" to="n01_n11" fromLane="0" toLane="0" via=":n01_1_0" tl="n01" linkIndex="1" dir="l" state="o"/>
    <connection from="n02_n12" to="n12_n11" fromLane="0" toLane="0" via=":n12_4_0" tl="n12" linkIndex="4" dir="r" state="O"/>
    <connection from="n02_n12" to="n12_n22" fromLane="0" toLane="0" via=":n12_5_0" tl="n12" linkIndex="5" dir="s" state="O"/>
    <connection from="n10_n00" to="n00_n01" fromLane="0" toLane="0" via=":n00_1_0" dir="r" state="M"/>
    <connection from="n10_n11" to="n11_n21" fromLane="0" toLane="0" via=":n11_6_0" tl="n11" linkIndex="6" dir="r" state="O"/>
    <connection from="n10_n11" to="n11_n12" fromLane="0" toLane="0" via=":n11_7_0" tl="n11" linkIndex="7" dir="s" state="O"/>
    <connection from="n10_n11" to="n11_n01" fromLane="0" toLane="0" via=":n11_8_0" tl="n11" linkIndex="8" dir="l" state="o"/>
    <connection from="n10_n20" to="n20_n21" fromLane="0" toLane="0" via=":n20_1_0" dir="l" state="M"/>
    <connection from="n11_n01" to="n01_n02" fromLane="0" toLane="0" via=":n01_2_0" tl="n01" linkIndex="2" dir="r" state="o"/>
    <connection from="n11_n01" to="n01_n00" fromLane="0" toLane="0" via=":n01_3_0" tl="n01" linkIndex="3" dir="l" state="o"/>
    <connection from="n11_n10" to="n10_n00" fromLane="0" toLane="0" via=":n10_0_0" tl="n10" linkIndex="0" dir="r" state="o"/>
    <connection from="n11_n10" to="n10_n20" fromLane="0" toLane="0" via=":n10_1_0" tl="n10" linkIndex="1" dir="l" state="o"/>
    <connection from="n11_n12" to="n12_n22" fromLane="0" toLane="0" via=":n12_2_0" tl="n12" linkIndex="2" dir="r" state="o"/>
    <connection from="n11_n12" to="n12_n02" fromLane="0" toLane="0" via=":n12_3_0" tl="n12" linkIndex="3" dir="l" state="o"/>
    <connection from="n11_n21" to="n21_n20" fromLane="0" toLane="0" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="n11_n21" to="n21_n22" fromLane="0" toLane="0" via=":n21_5_0" tl="n21" linkIndex="5" dir="l" state="o"/>
    <connection from="n12_n02" to="n02_n01" fromLane="0" toLane="0" via=":n02_0_0" dir="l" state="M"/>
    <connection from="n12_n11" to="n11_n01" fromLane="0" toLane="0" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="O"/>
    <connection from="n12_n11" to="n11_n10" fromLane="0" toLane="0" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="O"/>
    <connection from="n12_n11" to="n11_n21" fromLane="0" toLane="0" via=":n11_2_0" tl="n11" linkIndex="2" dir="l" state="o"/>
    <connection from="n12_n22" to="n22_n21" fromLane="0" toLane="0" via=":n22_1_0" dir="r" state="M"/>
    <connection from="n20_n10" to="n10_n11" fromLane="0" toLane="0" via=":n10_2_0" tl="n10" linkIndex="2" dir="r" state="O"/>
    <connection from="n20_n10" to="n10_n00" fromLane="0" toLane="0" via=":n10_3_0" tl="n10" linkIndex="3" dir="s" state="O"/>
    <connection from="n20_n21" to="n21_n22" fromLane="0" toLane="0" via=":n21_2_0" tl="n21" linkIndex="2" dir="s" state="O"/>
    <connection from="n20_n21" to="n21_n11" fromLane="0" toLane="0" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="n21_n11" to="n11_n12" fromLane="0" toLane="0" via=":n11_3_0" tl="n11" linkIndex="3" dir="r" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="0" toLane="0" via=":n11_4_0" tl="n11" linkIndex="4" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n10" fromLane="0" toLane="0" via=":n11_5_0" tl="n11" linkIndex="5" dir="l" state="o"/>
    <connection from="n21_n20" to="n20_n10" fromLane="0" toLane="0" via=":n20_0_0" dir="r" state="M"/>
    <connection from="n21_n22" to="n22_n12" fromLane="0" toLane="0" via=":n22_0_0" dir="l" state="M"/>
    <connection from="n22_n12" to="n12_n02" fromLane="0" toLane="0" via=":n12_0_0" tl="n12" linkIndex="0" dir="s" state="O"/>
    <connection from="n22_n12" to="n12_n11" fromLane="0" toLane="0" via=":n12_1_0" tl="n12" linkIndex="1" dir="l" state="o"/>
    <connection from="n22_n21" to="n21_n11" fromLane="0" toLane="0" via=":n21_0_0" tl="n21" linkIndex="0" dir="r" state="O"/>
    <connection from="n22_n21" to="n21_n20" fromLane="0" toLane="0" via=":n21_1_0" tl="n21" linkIndex="1" dir="s" state="O"/>

    <connection from=":n00_0" to="n00_n10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n00_1" to="n00_n01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n01_0" to="n01_n00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_1" to="n01_n11" fromLane="0" toLane="0" via=":n01_6_0" dir="l" state="m"/>
    <connection from=":n01_6" to="n01_n11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n01_2" to="n01_n02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n01_3" to="n01_n00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n01_4" to="n01_n11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n01_5" to="n01_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_0" to="n02_n01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n02_1" to="n02_n12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_0" to="n10_n00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_1" to="n10_n20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n10_2" to="n10_n11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_3" to="n10_n00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_4" to="n10_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_5" to="n10_n11" fromLane="0" toLane="0" via=":n10_6_0" dir="l" state="m"/>
    <connection from=":n10_6" to="n10_n11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_0" to="n11_n01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_1" to="n11_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_2" to="n11_n21" fromLane="0" toLane="0" via=":n11_12_0" dir="l" state="m"/>
    <connection from=":n11_12" to="n11_n21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_3" to="n11_n12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_4" to="n11_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_5" to="n11_n10" fromLane="0" toLane="0" via=":n11_13_0" dir="l" state="m"/>
    <connection from=":n11_13" to="n11_n10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_6" to="n11_n21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_7" to="n11_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_8" to="n11_n01" fromLane="0" toLane="0" via=":n11_14_0" dir="l" state="m"/>
    <connection from=":n11_14" to="n11_n01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_9" to="n11_n10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_10" to="n11_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_11" to="n11_n12" fromLane="0" toLane="0" via=":n11_15_0" dir="l" state="m"/>
    <connection from=":n11_15" to="n11_n12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_0" to="n12_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_1" to="n12_n11" fromLane="0" toLane="0" via=":n12_6_0" dir="l" state="m"/>
    <connection from=":n12_6" to="n12_n11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_2" to="n12_n22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_3" to="n12_n02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_4" to="n12_n11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_5" to="n12_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_0" to="n20_n10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_1" to="n20_n21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_0" to="n21_n11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_1" to="n21_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_2" to="n21_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_3" to="n21_n11" fromLane="0" toLane="0" via=":n21_6_0" dir="l" state="m"/>
    <connection from=":n21_6" to="n21_n11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_4" to="n21_n20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_5" to="n21_n22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n22_0" to="n22_n12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n22_1" to="n22_n21" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
