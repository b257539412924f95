<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <!-- sumo-ai2 calibrate, target safety, on i80-1600-carfollowing-dev.csv.xz: family krauss, 100 drivers drawn with seed 0; record: safety.json -->
  <vTypeDistribution id="car">
    <vType id="car_0" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1041" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_1" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0359" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_2" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2539" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_3" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0984" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_4" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9376" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_5" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1704" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_6" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.4775" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_7" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.3527" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_8" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8994" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_9" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7828" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_10" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9175" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_11" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0813" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_12" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.6024" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_13" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0140" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_14" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7866" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_15" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8931" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_16" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9356" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_17" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9898" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_18" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1850" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_19" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.3850" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_20" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0369" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_21" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.5005" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_22" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9080" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_23" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1675" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_24" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.3382" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_25" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0955" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_26" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8906" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_27" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8522" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_28" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9558" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_29" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1302" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_30" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8339" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_31" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0164" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_32" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0290" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_33" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2234" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_34" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1287" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_35" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1686" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_36" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9106" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_37" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0366" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_38" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2992" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_39" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.5483" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_40" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7840" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_41" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.5562" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_42" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.4929" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_43" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2984" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_44" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1426" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_45" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9904" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_46" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.5348" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_47" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.7377" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_48" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.6709" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_49" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.4815" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_50" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1692" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_51" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7939" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_52" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0692" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_53" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2589" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_54" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7784" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_55" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1802" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_56" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1903" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_57" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2713" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_58" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7987" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_59" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9088" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_60" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9609" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_61" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8015" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_62" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.6454" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_63" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9468" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_64" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1610" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_65" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0040" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_66" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.5832" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_67" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.4835" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_68" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2518" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_69" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.6208" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_70" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0842" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_71" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2674" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_72" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.3719" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_73" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9187" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_74" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.6793" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_75" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7722" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_76" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9088" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_77" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.3487" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_78" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.0834" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_79" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.7559" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_80" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1214" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_81" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9152" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_82" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9749" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_83" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8173" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_84" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7804" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_85" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2508" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_86" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.2357" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_87" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.4740" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_88" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8882" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_89" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.6251" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_90" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9969" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_91" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.5796" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_92" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9617" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_93" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.8924" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_94" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1385" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_95" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.3812" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_96" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="1.1138" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_97" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.9261" minGap="0.7875" actionStepLength="0.6000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_98" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7683" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
    <vType id="car_99" vClass="passenger" length="4.6" width="1.8" maxSpeed="50.0" speedFactor="normc(1.0,0.1,0.7,1.3)" color="yellow" carFollowModel="KraussPS" accel="1.5245" decel="5.1048" apparentDecel="5.1048" emergencyDecel="9.0000" tau="0.7569" minGap="0.7875" actionStepLength="0.5000" sigma="0.0006" probability="0.010000">
      <param key="sumo_ai2.calibration" value="routes/calibration/safety.json"/>
    </vType>
  </vTypeDistribution>
</additional>
