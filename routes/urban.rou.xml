<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand of the urban test grid: cars between the fringe edges (routed by SUMO at insertion), two bus lines
     stopping at their stops for 20 s, cars that park for 60 s in off-road parking areas, a few motorcycles. -->
<routes>
    <flow id="c_we" type="car" from="A1B1" to="C1D1" begin="0" end="3600" vehsPerHour="600" departLane="best"/>
    <flow id="c_ew" type="car" from="D2C2" to="B2A2" begin="0" end="3600" vehsPerHour="600" departLane="best"/>
    <flow id="c_sn" type="car" from="B0B1" to="B2B3" begin="0" end="3600" vehsPerHour="500" departLane="best"/>
    <flow id="c_ns" type="car" from="C3C2" to="C1C0" begin="0" end="3600" vehsPerHour="500" departLane="best"/>
    <flow id="c_turn" type="car" from="A2B2" to="C1C0" begin="0" end="3600" vehsPerHour="300" departLane="best"/>
    <flow id="m_sn" type="moto" from="C0C1" to="C2C3" begin="0" end="3600" vehsPerHour="60" departLane="best"/>
    <flow id="bus1" type="bus" from="A1B1" to="C1D1" begin="0" end="3600" period="120" departLane="0">
        <stop busStop="bs_b1c1" duration="20"/>
        <stop busStop="bs_c1d1" duration="20"/>
    </flow>
    <flow id="park1" type="car" from="A2B2" to="C2D2" begin="0" end="3600" period="40" departLane="best">
        <stop parkingArea="pa_b2c2" duration="60"/>
    </flow>
    <flow id="park2" type="car" from="C0C1" to="C2C3" begin="10" end="3600" period="40" departLane="best">
        <stop parkingArea="pa_c1c2" duration="60"/>
    </flow>
    <flow id="bus2" type="bus" from="D2C2" to="B2A2" begin="30" end="3600" period="120" departLane="0">
        <stop busStop="bs_c2b2" duration="20"/>
    </flow>
</routes>
