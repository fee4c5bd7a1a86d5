<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="frame" matchingRule="plug" terminalKind="wheelset_hunting.FrameConnection" description="To the bogie frame: its motion at the wheelset in, the suspension&apos;s reactions out">
      <TerminalMemberVariable variableName="frame_y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="frame_yd" memberName="yd" variableKind="signal"/>
      <TerminalMemberVariable variableName="frame_psi" memberName="psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="frame_psid" memberName="psid" variableKind="signal"/>
      <TerminalMemberVariable variableName="frame_force_y" memberName="force_y" variableKind="signal"/>
      <TerminalMemberVariable variableName="frame_moment_z" memberName="moment_z" variableKind="signal"/>
    </Terminal>
    <Terminal name="track" matchingRule="plug" terminalKind="wheelset_hunting.TrackAlignment" description="The lateral alignment of the track under the wheelset">
      <TerminalMemberVariable variableName="track_y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="track_yd" memberName="yd" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
