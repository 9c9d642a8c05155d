<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="nb_NO">
<context>
    <name>teachshow</name>
    <message>
        <source>Teach Me - Show Me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The program could not start:

%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I do</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>and %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceChart</name>
    <message>
        <source>How sure I was over the last minutes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>now</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move a step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I did</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::Language</name>
    <message>
        <source>There is no translation into “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::MainWindow</name>
    <message>
        <source>Teach Me – Show Me: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot has not said anything yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The house now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I did</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, then </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Room</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Since</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>“%1” is being tested</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test of “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Say something</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::StepListModel</name>
    <message>
        <source>%1. %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::TeachWizard</name>
    <message>
        <source>Teach me something new</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Priority</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actions</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> minutes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Details:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minutes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>O&amp;r: this is another way it can be (this one, or the one above)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>for more than</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> minutes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When I &amp;see you:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>you are</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At this time (a reminder)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After this time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At night</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>and</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
