<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T23:56:47.390100+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="4"/>
        <grid.length value="200"/>
    </grid_network>

    <output>
        <output-file value="urban.net.xml"/>
        <plain-output-prefix value="urban"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netgenerateConfiguration>
-->

<connections version="1.20" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1"/>

    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1"/>

    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1"/>

    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1"/>

    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1"/>

    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1"/>

    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1"/>

    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1"/>

    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1"/>

    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1"/>

    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1"/>

    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1"/>

    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1"/>

    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1"/>

    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1"/>

    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1"/>

    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1"/>

    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1"/>

    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1"/>

    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1"/>

    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1"/>

    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1"/>

    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1"/>

    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1"/>

    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1"/>

    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1"/>

    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1"/>

    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1"/>

    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1"/>

    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1"/>

    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1"/>

    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1"/>

    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1"/>

    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1"/>

    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1"/>

    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1"/>

    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1"/>

    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1"/>

    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1"/>

    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1"/>

    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1"/>

    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1"/>

    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1"/>

    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1"/>

    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1"/>

    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1"/>

    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1"/>

</connections>
