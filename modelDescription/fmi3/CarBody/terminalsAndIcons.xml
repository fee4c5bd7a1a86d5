<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="front" matchingRule="plug" terminalKind="wheelset_hunting.SecondaryConnection" description="To the front bogie frame (its carbody terminal): its motion in, the pivot&apos;s out">
      <TerminalMemberVariable variableName="front_frame_y" memberName="frame_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_frame_yd" memberName="frame_yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_frame_psi" memberName="frame_psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_frame_psid" memberName="frame_psid" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_pivot_y" memberName="carbody_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_pivot_yd" memberName="carbody_yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_pivot_psi" memberName="carbody_psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="front_pivot_psid" memberName="carbody_psid" variableKind="signal"/>
    </Terminal>
    <Terminal name="rear" matchingRule="plug" terminalKind="wheelset_hunting.SecondaryConnection" description="To the rear bogie frame (its carbody terminal): its motion in, the pivot&apos;s out">
      <TerminalMemberVariable variableName="rear_frame_y" memberName="frame_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_frame_yd" memberName="frame_yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_frame_psi" memberName="frame_psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_frame_psid" memberName="frame_psid" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_pivot_y" memberName="carbody_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_pivot_yd" memberName="carbody_yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_pivot_psi" memberName="carbody_psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="rear_pivot_psid" memberName="carbody_psid" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
