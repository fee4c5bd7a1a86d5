<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="front" matchingRule="plug" terminalKind="wheelset_hunting.FrameConnection" description="To the front wheelset">
      <TerminalMemberVariable variableName="front_y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_yd" memberName="yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_psi" memberName="psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_psid" memberName="psid" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_force_y" memberName="force_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_moment_z" memberName="moment_z" variableKind="signal"/>
    </Terminal>
    <Terminal name="rear" matchingRule="plug" terminalKind="wheelset_hunting.FrameConnection" description="To the rear wheelset">
      <TerminalMemberVariable variableName="rear_y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_yd" memberName="yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_psi" memberName="psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_psid" memberName="psid" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_force_y" memberName="force_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_moment_z" memberName="moment_z" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
