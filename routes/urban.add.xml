<?xml version="1.0" encoding="UTF-8"?>
<!-- Bus stops and off-road parking areas of the urban test grid (networks/urban). -->
<additional>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" speedFactor="normc(1,0.1,0.7,1.3)"/>
    <vType id="bus" vClass="bus" length="12" width="2.5" accel="1.2" decel="4" speedFactor="0.9"/>
    <vType id="moto" vClass="motorcycle" length="2.2" width="0.9"/>
    <busStop id="bs_b1c1" lane="B1C1_0" startPos="80" endPos="100" lines="1"/>
    <busStop id="bs_c1d1" lane="C1D1_0" startPos="80" endPos="100" lines="1"/>
    <busStop id="bs_c2b2" lane="C2B2_0" startPos="80" endPos="100" lines="2"/>
    <parkingArea id="pa_b2c2" lane="B2C2_0" startPos="40" endPos="90" roadsideCapacity="6" onRoad="false"/>
    <parkingArea id="pa_c1c2" lane="C1C2_0" startPos="40" endPos="90" roadsideCapacity="6" onRoad="false"/>
</additional>
