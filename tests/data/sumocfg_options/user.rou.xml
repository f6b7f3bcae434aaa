<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <flow id="f" type="car" route="routeRight" begin="10" end="25" period="2" departLane="1" departSpeed="max" departPos="900"/>
</routes>
