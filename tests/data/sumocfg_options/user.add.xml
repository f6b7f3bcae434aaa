<?xml version="1.0" encoding="UTF-8"?>
<!-- The route the vehicles use lives here (SUMO loads additional files before routes), and
     two outputs of the user's own: an E1 detector and an edgeData. -->
<additional>
    <vType id="car" vClass="passenger" length="4.5" sigma="0"/>
    <route id="routeRight" edges="short_a short_b"/>
    <inductionLoop id="user_loop" lane="short_a_1" pos="300" period="5" file="user_e1.xml"/>
    <edgeData id="user_edges" period="10" file="user_edges.xml"/>
</additional>
