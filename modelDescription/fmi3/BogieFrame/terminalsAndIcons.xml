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
    <Terminal name="carbody" matchingRule="plug" terminalKind="wheelset_hunting.SecondaryConnection" description="To the carbody (a CarBody FMU&apos;s front or rear terminal): the frame&apos;s motion at the pivot out, the carbody&apos;s there in">
      <TerminalMemberVariable variableName="y" memberName="frame_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="yd" memberName="frame_yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="psi" memberName="frame_psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="psid" memberName="frame_psid" variableKind="signal"/>
      <TerminalMemberVariable variableName="carbody_y" memberName="carbody_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="carbody_yd" memberName="carbody_yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="carbody_psi" memberName="carbody_psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="carbody_psid" memberName="carbody_psid" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
