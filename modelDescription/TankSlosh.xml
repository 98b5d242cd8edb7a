<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TankSlosh" guid="{6f0d3b8e-2a41-4c7e-9d15-7b3a90c2e5f1}" description="Quasi-static liquid cargo loads of a partly-filled cleanbore tank (Kang 2001)" generationTool="tankdyn 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TankSlosh" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason"/>
    <Category name="logStatusDiscard" description="Steps the model cannot complete (fmi2Discard), with the reason"/>
    <Category name="logCalls" description="Trace of the fmi2 function calls (debug logging only)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="tank.shape" valueReference="0" description="cross-section: a name of data/tank_catalog.csv (e.g. circular, modified_oval, elliptic, modified_square, OPT1)" causality="parameter" variability="fixed" initial="exact">
      <String start="modified_oval"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="tank.length" valueReference="1" description="length of the cleanbore tank (flat heads), m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="12.19"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="cargo.fill" valueReference="2" description="volume fill ratio (wetted cross-section area / total area), in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="cargo.density" valueReference="3" description="liquid density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="cargo.mode" valueReference="4" description="0 = quasi_static (free surface follows the specific force), 1 = rigid (cargo frozen at its static position)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="accel.x" valueReference="10" description="kinematic acceleration of the tank along its x axis (forward; braking is negative)" causality="input" variability="continuous">
      <Real unit="m/s2" displayUnit="g" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="accel.y" valueReference="11" description="kinematic acceleration of the tank along its y axis (left; a left turn is positive)" causality="input" variability="continuous">
      <Real unit="m/s2" displayUnit="g" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="accel.z" valueReference="12" description="kinematic acceleration of the tank along its z axis (up), 0 on a level road" causality="input" variability="continuous">
      <Real unit="m/s2" displayUnit="g" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="tank.roll" valueReference="13" description="roll angle of the tank, positive right side down" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="tank.pitch" valueReference="14" description="pitch angle of the tank, positive nose down" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="cargo.cg.x" valueReference="20" description="cargo centre of gravity, x (tank frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="cargo.cg.y" valueReference="21" description="cargo centre of gravity, y (tank frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="cargo.cg.z" valueReference="22" description="cargo centre of gravity, z above the lowest point of the section" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="cargo.mass" valueReference="23" description="cargo mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="cargo.Ixx" valueReference="24" description="cargo moment of inertia about the x axis through the cargo c.g. (tank axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="cargo.Iyy" valueReference="25" description="cargo moment of inertia about the y axis through the cargo c.g. (tank axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="cargo.Izz" valueReference="26" description="cargo moment of inertia about the z axis through the cargo c.g. (tank axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="cargo.force.x" valueReference="27" description="force of the liquid on the tank, x: m (g_tank - a_tank)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="cargo.force.y" valueReference="28" description="force of the liquid on the tank, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="cargo.force.z" valueReference="29" description="force of the liquid on the tank, z (negative: weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="cargo.moment.x" valueReference="30" description="moment of the liquid on the tank about the tank origin, x (cg x force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="cargo.moment.y" valueReference="31" description="moment about the tank origin, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="cargo.moment.z" valueReference="32" description="moment about the tank origin, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="6 7 8 9 10"/>
      <Unknown index="12" dependencies="6 7 8 9 10"/>
      <Unknown index="13" dependencies="6 7 8 9 10"/>
      <Unknown index="14" dependencies="6 7 8 9 10"/>
      <Unknown index="15" dependencies="6 7 8 9 10"/>
      <Unknown index="16" dependencies="6 7 8 9 10"/>
      <Unknown index="17" dependencies="6 7 8 9 10"/>
      <Unknown index="18" dependencies="6 7 8 9 10"/>
      <Unknown index="19" dependencies="6 7 8 9 10"/>
      <Unknown index="20" dependencies="6 7 8 9 10"/>
      <Unknown index="21" dependencies="6 7 8 9 10"/>
      <Unknown index="22" dependencies="6 7 8 9 10"/>
      <Unknown index="23" dependencies="6 7 8 9 10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
