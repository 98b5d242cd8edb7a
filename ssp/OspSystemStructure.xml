<?xml version="1.0" encoding="UTF-8"?>
<!-- The TankVehicle + AbsController system of ssp/SystemStructure.ssd for libcosim's
     OspSystemStructure loader (sources relative to this file: `tankdyn package` copies it
     to fmu/ next to the FMUs). The master sets steer and brake.treadle_pressure (both FMUs). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.002</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="vehicle" source="TankVehicle.fmu">
      <InitialValues>
        <InitialValue variable="road.mu"><Real value="0.5"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="abs" source="AbsController.fmu"/>
  </Simulators>
  <Connections>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[0]"/><Variable simulator="abs" name="wheel.omega[0]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[1]"/><Variable simulator="abs" name="wheel.omega[1]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[2]"/><Variable simulator="abs" name="wheel.omega[2]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[3]"/><Variable simulator="abs" name="wheel.omega[3]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[4]"/><Variable simulator="abs" name="wheel.omega[4]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[5]"/><Variable simulator="abs" name="wheel.omega[5]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[6]"/><Variable simulator="abs" name="wheel.omega[6]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[7]"/><Variable simulator="abs" name="wheel.omega[7]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[8]"/><Variable simulator="abs" name="wheel.omega[8]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[9]"/><Variable simulator="abs" name="wheel.omega[9]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[10]"/><Variable simulator="abs" name="wheel.omega[10]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="wheel.omega[11]"/><Variable simulator="abs" name="wheel.omega[11]"/></VariableConnection>
    <VariableConnection><Variable simulator="vehicle" name="tractor.speed"/><Variable simulator="abs" name="vehicle.speed"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[0]"/><Variable simulator="vehicle" name="brake.pressure_cmd[0]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[1]"/><Variable simulator="vehicle" name="brake.pressure_cmd[1]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[2]"/><Variable simulator="vehicle" name="brake.pressure_cmd[2]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[3]"/><Variable simulator="vehicle" name="brake.pressure_cmd[3]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[4]"/><Variable simulator="vehicle" name="brake.pressure_cmd[4]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[5]"/><Variable simulator="vehicle" name="brake.pressure_cmd[5]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[6]"/><Variable simulator="vehicle" name="brake.pressure_cmd[6]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[7]"/><Variable simulator="vehicle" name="brake.pressure_cmd[7]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[8]"/><Variable simulator="vehicle" name="brake.pressure_cmd[8]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[9]"/><Variable simulator="vehicle" name="brake.pressure_cmd[9]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[10]"/><Variable simulator="vehicle" name="brake.pressure_cmd[10]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.pressure_cmd[11]"/><Variable simulator="vehicle" name="brake.pressure_cmd[11]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[0]"/><Variable simulator="vehicle" name="brake.override[0]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[1]"/><Variable simulator="vehicle" name="brake.override[1]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[2]"/><Variable simulator="vehicle" name="brake.override[2]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[3]"/><Variable simulator="vehicle" name="brake.override[3]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[4]"/><Variable simulator="vehicle" name="brake.override[4]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[5]"/><Variable simulator="vehicle" name="brake.override[5]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[6]"/><Variable simulator="vehicle" name="brake.override[6]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[7]"/><Variable simulator="vehicle" name="brake.override[7]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[8]"/><Variable simulator="vehicle" name="brake.override[8]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[9]"/><Variable simulator="vehicle" name="brake.override[9]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[10]"/><Variable simulator="vehicle" name="brake.override[10]"/></VariableConnection>
    <VariableConnection><Variable simulator="abs" name="brake.override[11]"/><Variable simulator="vehicle" name="brake.override[11]"/></VariableConnection>
  </Connections>
</OspSystemStructure>
