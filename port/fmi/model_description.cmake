# Writes modelDescription.xml and fmi_guid.h from variables.def (the FMU's one variable table).
# rtire_fmi_model_description(<table> <xml out> <guid header out>)
# The GUID is the SHA-256 of the table laid out as a UUID: it changes whenever the table does.

function(_rtire_fmi_xml_escape text out)
  string(REPLACE "&" "&amp;" text "${text}")
  string(REPLACE "<" "&lt;" text "${text}")
  string(REPLACE ">" "&gt;" text "${text}")
  string(REPLACE "\"" "&quot;" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(rtire_fmi_model_description table xml_out guid_out)
  file(SHA256 ${table} sha)
  string(SUBSTRING ${sha} 0 8 g1)
  string(SUBSTRING ${sha} 8 4 g2)
  string(SUBSTRING ${sha} 12 4 g3)
  string(SUBSTRING ${sha} 16 4 g4)
  string(SUBSTRING ${sha} 20 12 g5)
  set(guid "{${g1}-${g2}-${g3}-${g4}-${g5}}")

  set(re "^RTIRE_FMI_VAR\\(([0-9]+), ([A-Za-z]+), ([a-z]+), ([a-z]+), ([a-z]+), \"([^\"]*)\", \"([^\"]*)\", ([^,]+), \"([^\"]*)\", [^)]+\\)$")
  file(STRINGS ${table} lines REGEX "^RTIRE_FMI_VAR\\(")
  set(vars "")
  set(outputs "")
  set(unknowns "")
  set(index 0)
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "${re}")
      message(FATAL_ERROR "${table}: cannot read the line\n  ${line}")
    endif()
    set(vr ${CMAKE_MATCH_1})
    set(type ${CMAKE_MATCH_2})
    set(causality ${CMAKE_MATCH_3})
    set(variability ${CMAKE_MATCH_4})
    set(initial ${CMAKE_MATCH_5})
    _rtire_fmi_xml_escape("${CMAKE_MATCH_6}" name)
    set(unit "${CMAKE_MATCH_7}")
    string(STRIP "${CMAKE_MATCH_8}" start)
    _rtire_fmi_xml_escape("${CMAKE_MATCH_9}" description)
    math(EXPR index "${index} + 1")
    # C++ literals to XML: "text" -> text; true/false stay; numbers stay.
    if(start MATCHES "^\"(.*)\"$")
      set(start "${CMAKE_MATCH_1}")
    endif()
    _rtire_fmi_xml_escape("${start}" start)
    set(attrs "")
    if(type STREQUAL "Real" AND NOT unit STREQUAL "")
      string(APPEND attrs " unit=\"${unit}\"")
    endif()
    if(NOT initial STREQUAL "calculated")
      string(APPEND attrs " start=\"${start}\"")
    endif()
    set(initial_attr "")
    if(NOT initial STREQUAL "none")
      set(initial_attr " initial=\"${initial}\"")
    endif()
    string(APPEND vars
      "    <!-- ${index} -->\n"
      "    <ScalarVariable name=\"${name}\" valueReference=\"${vr}\" description=\"${description}\"\n"
      "      causality=\"${causality}\" variability=\"${variability}\"${initial_attr}>\n"
      "      <${type}${attrs}/>\n"
      "    </ScalarVariable>\n")
    if(causality STREQUAL "output")
      string(APPEND outputs "      <Unknown index=\"${index}\"/>\n")
      if(initial STREQUAL "calculated" OR initial STREQUAL "approx")
        string(APPEND unknowns "      <Unknown index=\"${index}\"/>\n")
      endif()
    endif()
  endforeach()

  set(xml "<?xml version=\"1.0\" encoding=\"UTF-8\"?>
<fmiModelDescription
  fmiVersion=\"2.0\"
  modelName=\"rtire_tyre\"
  guid=\"${guid}\"
  description=\"rtire tyre at wheel level: wheel-centre kinematics in, the tyre wrench out, on a fixed step\"
  version=\"${PROJECT_VERSION}\"
  generationTool=\"rtire port/fmi/model_description.cmake\"
  variableNamingConvention=\"structured\"
  numberOfEventIndicators=\"0\">
  <CoSimulation
    modelIdentifier=\"rtire_tyre\"
    needsExecutionTool=\"false\"
    canHandleVariableCommunicationStepSize=\"true\"
    canInterpolateInputs=\"false\"
    maxOutputDerivativeOrder=\"0\"
    canRunAsynchronuously=\"false\"
    canBeInstantiatedOnlyOncePerProcess=\"false\"
    canNotUseMemoryManagementFunctions=\"false\"
    canGetAndSetFMUstate=\"true\"
    canSerializeFMUstate=\"true\"
    providesDirectionalDerivative=\"false\"/>
  <UnitDefinitions>
    <Unit name=\"s\"><BaseUnit s=\"1\"/></Unit>
    <Unit name=\"m\"><BaseUnit m=\"1\"/></Unit>
    <Unit name=\"m/s\"><BaseUnit m=\"1\" s=\"-1\"/></Unit>
    <Unit name=\"rad\"><BaseUnit rad=\"1\"/></Unit>
    <Unit name=\"rad/s\"><BaseUnit rad=\"1\" s=\"-1\"/></Unit>
    <Unit name=\"N\"><BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/></Unit>
    <Unit name=\"N.m\"><BaseUnit kg=\"1\" m=\"2\" s=\"-2\"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name=\"logStatusError\" description=\"errors: bad parameters, bad property files, calls out of order\"/>
    <Category name=\"logStatusWarning\" description=\"rejected inputs (the outputs are held)\"/>
    <Category name=\"logEvents\" description=\"initialisation: the property file and law in use\"/>
  </LogCategories>
  <DefaultExperiment startTime=\"0\" stepSize=\"0.001\"/>
  <ModelVariables>
${vars}  </ModelVariables>
  <ModelStructure>
    <Outputs>
${outputs}    </Outputs>
    <InitialUnknowns>
${unknowns}    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
")
  file(CONFIGURE OUTPUT ${xml_out} CONTENT "${xml}")
  file(CONFIGURE OUTPUT ${guid_out} CONTENT
    "// Generated from port/fmi/variables.def by model_description.cmake: do not edit.\n#define RTIRE_FMI_GUID \"${guid}\"\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${table})
endfunction()
