<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QLineEdit</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>&amp;Ausschneiden</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>&amp;Kopieren</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>Einf&amp;ügen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Select All</source>
        <translation>Alles auswählen</translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Ja</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Nein</translation>
    </message>
</context>
<context>
    <name>QTabBar</name>
    <message>
        <source>Scroll Left</source>
        <translation>Nach links blättern</translation>
    </message>
    <message>
        <source>Scroll Right</source>
        <translation>Nach rechts blättern</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>Commit</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Hilfe</translation>
    </message>
</context>
<context>
    <name>teachshow</name>
    <message>
        <source>Teach Me - Show Me</source>
        <translation>Teach Me - Show Me</translation>
    </message>
    <message>
        <source>The program could not start:

%1</source>
        <translation>Das Programm konnte nicht starten:

%1</translation>
    </message>
    <message>
        <source>This database is in use by another program: %1 (process %2) on %3, since %4.</source>
        <translation>Diese Datenbank wird von einem anderen Programm benutzt: %1 (Prozess %2) auf %3, seit %4.</translation>
    </message>
    <message>
        <source>You can look at it read-only: nothing is saved and the house does not run.</source>
        <translation>Sie können sie schreibgeschützt ansehen: Es wird nichts gespeichert, und das Haus läuft nicht.</translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation>&amp;Schreibgeschützt öffnen</translation>
    </message>
    <message>
        <source>This database belongs to the house &quot;%1&quot;; replace it with &quot;%2&quot;?</source>
        <translation>Diese Datenbank gehört zum Haus „%1“; durch „%2“ ersetzen?</translation>
    </message>
    <message>
        <source>A backup copy of the database is written first. Sensors the new house lacks keep their history but are no longer shown.</source>
        <translation>Zuerst wird eine Sicherungskopie der Datenbank geschrieben. Sensoren, die das neue Haus nicht hat, behalten ihren Verlauf, werden aber nicht mehr angezeigt.</translation>
    </message>
    <message>
        <source>&amp;Replace the house</source>
        <translation>Das Haus &amp;ersetzen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>This database is in use by another program.</source>
        <translation>Diese Datenbank wird von einem anderen Programm verwendet.</translation>
    </message>
</context>
<context>
    <name>ts::Actions</name>
    <message>
        <source>send %1 to %2</source>
        <translation>%1 an %2 senden</translation>
    </message>
    <message>
        <source>there is no outbox to send messages from</source>
        <translation>es gibt keinen Postausgang, aus dem Nachrichten gesendet werden können</translation>
    </message>
    <message>
        <source>go into the %1</source>
        <translation>in den Raum %1 fahren</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>zu %1 fahren</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1</source>
        <translation>der Roboter kann nicht zu %1 fahren</translation>
    </message>
    <message>
        <source>go to where I am</source>
        <translation>zu mir kommen</translation>
    </message>
    <message>
        <source>raise the tray</source>
        <translation>das Tablett heben</translation>
    </message>
    <message>
        <source>lower the tray</source>
        <translation>das Tablett senken</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>%1 sagen</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>count one more in %1</source>
        <translation>bei %1 eins weiterzählen</translation>
    </message>
    <message>
        <source>remember that %1 is %2</source>
        <translation>sich merken, dass %1 %2 ist</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>%1 auf %2 setzen</translation>
    </message>
    <message>
        <source>there is no sensor %1 any more</source>
        <translation>den Sensor %1 gibt es nicht mehr</translation>
    </message>
    <message>
        <source>wait %1</source>
        <translation>%1 warten</translation>
    </message>
    <message>
        <source>not sent again: the same message went to %1 at %2</source>
        <translation>nicht erneut gesendet: dieselbe Nachricht ging um %2 an %1</translation>
    </message>
    <message>
        <source>white</source>
        <translation>weiß</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>gelb</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rot</translation>
    </message>
    <message>
        <source>green</source>
        <translation>grün</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>blau</translation>
    </message>
    <message>
        <source>turn the light off</source>
        <translation>das Licht ausschalten</translation>
    </message>
    <message>
        <source>turn the light %1</source>
        <translation>das Licht %1 leuchten lassen</translation>
    </message>
    <message>
        <source>nod</source>
        <translation>nicken</translation>
    </message>
    <message>
        <source>look down</source>
        <translation>nach unten schauen</translation>
    </message>
    <message>
        <source>lean back</source>
        <translation>sich zurücklehnen</translation>
    </message>
    <message>
        <source>shake the torso</source>
        <translation>den Oberkörper schütteln</translation>
    </message>
    <message>
        <source>stand up straight</source>
        <translation>sich gerade aufrichten</translation>
    </message>
    <message>
        <source>ask %1 on the screen (%2)</source>
        <translation>auf dem Bildschirm %1 fragen (%2)</translation>
    </message>
    <message>
        <source>the last step did not work (%1)</source>
        <translation>der letzte Schritt hat nicht geklappt (%1)</translation>
    </message>
    <message>
        <source>the house changed</source>
        <translation>das Haus hat sich verändert</translation>
    </message>
    <message>
        <source>the house kept changing while I tried</source>
        <translation>das Haus hat sich ständig verändert, während ich es versuchte</translation>
    </message>
    <message>
        <source>nothing to do</source>
        <translation>nichts zu tun</translation>
    </message>
    <message>
        <source>plan again to %1 (%2): %3</source>
        <translation>neu planen, um %1 (%2): %3</translation>
    </message>
    <message>
        <source>plan to %1: %2</source>
        <translation>Plan, um %1: %2</translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>weil %1</translation>
    </message>
    <message>
        <source>bring me the %1</source>
        <translation>mir %1 bringen</translation>
    </message>
    <message>
        <source>take the %1 to the %2</source>
        <translation>%1 zu %2 bringen</translation>
    </message>
    <message>
        <source>carry the %1 to the %2</source>
        <translation>%1 zu %2 tragen</translation>
    </message>
    <message>
        <source>clear the %1 (things go to the %2)</source>
        <translation>%1 abräumen (die Dinge kommen zu %2)</translation>
    </message>
    <message>
        <source>the plans for fetching and carrying could not be read: %1</source>
        <translation>die Pläne zum Holen und Tragen konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>this house has no such object</source>
        <translation>dieses Haus hat keinen solchen Gegenstand</translation>
    </message>
    <message>
        <source>basic</source>
        <translation>neutrales</translation>
    </message>
    <message>
        <source>happy</source>
        <translation>fröhliches</translation>
    </message>
    <message>
        <source>sad</source>
        <translation>trauriges</translation>
    </message>
    <message>
        <source>surprised</source>
        <translation>überraschtes</translation>
    </message>
    <message>
        <source>show a %1 face</source>
        <translation>ein %1 Gesicht zeigen</translation>
    </message>
    <message>
        <source>offer %1 on the screen</source>
        <translation>%1 auf dem Bildschirm anbieten</translation>
    </message>
    <message>
        <source>take %1 off the screen</source>
        <translation>%1 vom Bildschirm nehmen</translation>
    </message>
    <message>
        <source>I do not know how to %1</source>
        <translation>ich weiß nicht, wie ich %1</translation>
    </message>
    <message>
        <source>I could not work out how to %1: the plan would be too long</source>
        <translation>ich konnte nicht herausfinden, wie ich %1: der Plan wäre zu lang</translation>
    </message>
    <message>
        <source>there is no way I can %1 now</source>
        <translation>ich kann jetzt auf keinen Fall %1</translation>
    </message>
    <message>
        <source>pick up the %1 onto the tray</source>
        <translation>%1 aufnehmen und auf das Tablett stellen</translation>
    </message>
    <message>
        <source>put the %1 down here</source>
        <translation>%1 hier abstellen</translation>
    </message>
    <message>
        <source>offer the %1 on the tray</source>
        <translation>%1 auf dem Tablett reichen</translation>
    </message>
    <message>
        <source>ask for the %1 to be put on the tray</source>
        <translation>darum bitten, %1 auf das Tablett zu stellen</translation>
    </message>
    <message>
        <source>my tray</source>
        <translation>mein Tablett</translation>
    </message>
    <message>
        <source>you</source>
        <translation>Sie</translation>
    </message>
    <message>
        <source>I cannot fetch or carry anything: %1</source>
        <translation>Ich kann nichts holen oder tragen: %1</translation>
    </message>
    <message>
        <source>A planning file was left out: %1</source>
        <translation>Eine Planungsdatei wurde weggelassen: %1</translation>
    </message>
</context>
<context>
    <name>ts::Behaviours</name>
    <message>
        <source>there is no room for another taught sensor (ids %1 to %2 are all used)</source>
        <translation>für einen weiteren gelernten Sensor ist kein Platz mehr (die Nummern %1 bis %2 sind alle belegt)</translation>
    </message>
    <message>
        <source>the behaviour needs a name</source>
        <translation>die Aufgabe braucht einen Namen</translation>
    </message>
    <message>
        <source>there is no step for the robot to do</source>
        <translation>es gibt keinen Schritt, den der Roboter tun soll</translation>
    </message>
    <message>
        <source>the priority must be between 0 and 1000</source>
        <translation>die Priorität muss zwischen 0 und 1000 liegen</translation>
    </message>
    <message>
        <source>there are no words to say</source>
        <translation>es gibt keine Worte, die gesagt werden sollen</translation>
    </message>
    <message>
        <source>the place %1 is not in this house</source>
        <translation>den Ort %1 gibt es in diesem Haus nicht</translation>
    </message>
    <message>
        <source>there is no skill called %1</source>
        <translation>es gibt keine Fähigkeit namens %1</translation>
    </message>
    <message>
        <source>there is no behaviour %1</source>
        <translation>es gibt keine Aufgabe %1</translation>
    </message>
    <message>
        <source>there is already a behaviour called %1</source>
        <translation>es gibt schon eine Aufgabe namens %1</translation>
    </message>
    <message>
        <source>the behaviour could not be renamed to %1: %2</source>
        <translation>die Aufgabe konnte nicht in %1 umbenannt werden: %2</translation>
    </message>
    <message>
        <source>the behaviour %1 cannot be used: %2</source>
        <translation>die Aufgabe %1 kann nicht verwendet werden: %2</translation>
    </message>
    <message>
        <source>a behaviour needs a name</source>
        <translation>eine Aufgabe braucht einen Namen</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be saved: %2</source>
        <translation>die Aufgabe %1 konnte nicht gespeichert werden: %2</translation>
    </message>
    <message>
        <source>the action</source>
        <translation>die Aktion ausführen</translation>
    </message>
    <message>
        <source>could not %1</source>
        <translation>konnte nicht %1</translation>
    </message>
    <message>
        <source>could not %1: %2</source>
        <translation>konnte nicht %1: %2</translation>
    </message>
    <message>
        <source>part of %1</source>
        <translation>Teil von %1</translation>
    </message>
    <message>
        <source>skills run each other too deeply (at %1)</source>
        <translation>Fähigkeiten starten einander zu tief verschachtelt (bei %1)</translation>
    </message>
    <message>
        <source>skip %1</source>
        <translation>%1 überspringen</translation>
    </message>
    <message>
        <source>%1 does not hold</source>
        <translation>nicht erfüllt: %1</translation>
    </message>
    <message>
        <source>the message to %1 could not be kept: %2</source>
        <translation>die Nachricht an %1 konnte nicht gespeichert werden: %2</translation>
    </message>
    <message>
        <source>it was changed, disabled or deleted</source>
        <translation>die Aufgabe wurde geändert, ausgeschaltet oder gelöscht</translation>
    </message>
    <message>
        <source>%1 no longer holds</source>
        <translation>nicht mehr erfüllt: %1</translation>
    </message>
    <message>
        <source>%1 (priority %2) has a higher priority</source>
        <translation>%1 (Priorität %2) hat Vorrang</translation>
    </message>
    <message>
        <source>all its actions are done</source>
        <translation>alle ihre Aktionen sind erledigt</translation>
    </message>
    <message>
        <source>it will try again after %1, at %2 at the earliest</source>
        <translation>neuer Versuch nach %1, frühestens um %2</translation>
    </message>
    <message>
        <source>the skill needs a name</source>
        <translation>die Fähigkeit braucht einen Namen</translation>
    </message>
    <message>
        <source>there is no step in the skill %1</source>
        <translation>die Fähigkeit %1 hat keinen Schritt</translation>
    </message>
    <message>
        <source> runs </source>
        <translation> startet </translation>
    </message>
    <message>
        <source>, which runs </source>
        <translation>, und diese startet </translation>
    </message>
    <message>
        <source>the skill would run itself for ever: %1</source>
        <translation>die Fähigkeit würde sich endlos selbst starten: %1</translation>
    </message>
    <message>
        <source>the skill %1 is used by %2</source>
        <translation>die Fähigkeit %1 wird von %2 verwendet</translation>
    </message>
    <message>
        <source>Lowers the tray when nothing is on it.</source>
        <translation>Senkt das Tablett, wenn nichts darauf liegt.</translation>
    </message>
    <message>
        <source>Goes to the person and lowers the tray if it is empty.</source>
        <translation>Fährt zur Person und senkt das Tablett, wenn es leer ist.</translation>
    </message>
    <message>
        <source>Goes to the place %1.</source>
        <translation>Fährt zum Ort %1.</translation>
    </message>
    <message>
        <source>there is no time for the reminder</source>
        <translation>für die Erinnerung fehlt die Uhrzeit</translation>
    </message>
    <message>
        <source>the time of the reminder is not a time of day</source>
        <translation>die Zeit der Erinnerung ist keine Uhrzeit</translation>
    </message>
    <message>
        <source>a reminder cannot be at midnight itself: choose 00:01 or later</source>
        <translation>eine Erinnerung kann nicht genau um Mitternacht sein: Wählen Sie 00:01 oder später</translation>
    </message>
    <message>
        <source>there are no words for the robot to say</source>
        <translation>es gibt keine Worte, die der Roboter sagen soll</translation>
    </message>
    <message>
        <source>the robot can say it again after at most 12 hours</source>
        <translation>der Roboter kann es höchstens nach 12 Stunden noch einmal sagen</translation>
    </message>
    <message>
        <source>Every day</source>
        <translation>Jeden Tag</translation>
    </message>
    <message>
        <source>On %1</source>
        <translation>Immer %1</translation>
    </message>
    <message>
        <source>(no time)</source>
        <translation>(keine Uhrzeit)</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>%1 sagen</translation>
    </message>
    <message>
        <source>%1 at %2: %3.</source>
        <translation>%1 um %2: %3.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <source>If I have not answered, say it again after %1.</source>
        <translation>Wenn ich nicht geantwortet habe, nach %1 noch einmal sagen.</translation>
    </message>
    <message>
        <source>Re-arms %1 for its next day.</source>
        <translation>Macht %1 für den nächsten Tag wieder bereit.</translation>
    </message>
    <message>
        <source>Says %1 again when it was not answered.</source>
        <translation>Sagt %1 noch einmal, wenn keine Antwort kam.</translation>
    </message>
    <message>
        <source>there is no event to react to</source>
        <translation>es gibt kein Ereignis, auf das reagiert werden soll</translation>
    </message>
    <message>
        <source>(no event)</source>
        <translation>(kein Ereignis)</translation>
    </message>
    <message>
        <source> while </source>
        <translation> und zugleich: </translation>
    </message>
    <message>
        <source>Whenever %1: %2.</source>
        <translation>Immer wenn: %1. Dann: %2.</translation>
    </message>
    <message>
        <source>Once each time it happens.</source>
        <translation>Jedes Mal nur einmal.</translation>
    </message>
    <message>
        <source>there is no condition saying when</source>
        <translation>es gibt keine Bedingung, die sagt, wann</translation>
    </message>
    <message>
        <source>If %1: %2.</source>
        <translation>Wenn: %1. Dann: %2.</translation>
    </message>
    <message>
        <source>Once each time this becomes true.</source>
        <translation>Jedes Mal nur einmal, wenn es eintritt.</translation>
    </message>
    <message>
        <source>Re-arms %1 once it is over.</source>
        <translation>Macht %1 wieder bereit, wenn es vorbei ist.</translation>
    </message>
    <message>
        <source>Notices each time it happens, for %1.</source>
        <translation>Bemerkt für %1 jedes Mal, wenn es geschieht.</translation>
    </message>
    <message>
        <source>Repeats %1 every %2.</source>
        <translation>Wiederholt %1 alle %2.</translation>
    </message>
    <message>
        <source>there is no condition saying what must last</source>
        <translation>es gibt keine Bedingung, die sagt, was andauern muss</translation>
    </message>
    <message>
        <source>how long it must last is missing</source>
        <translation>es fehlt, wie lange es andauern muss</translation>
    </message>
    <message>
        <source>how often to repeat cannot be negative</source>
        <translation>wie oft wiederholt wird, kann nicht negativ sein</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1, seit mehr als %2</translation>
    </message>
    <message>
        <source>, and </source>
        <translation>, und </translation>
    </message>
    <message>
        <source>When %1: %2.</source>
        <translation>Wenn: %1. Dann: %2.</translation>
    </message>
    <message>
        <source>Again every %1 while it is still so.</source>
        <translation>Alle %1 noch einmal, solange es so bleibt.</translation>
    </message>
    <message>
        <source>Once each time.</source>
        <translation>Jedes Mal nur einmal.</translation>
    </message>
    <message>
        <source>there is no condition saying when to start reminding</source>
        <translation>es gibt keine Bedingung, die sagt, wann das Erinnern beginnt</translation>
    </message>
    <message>
        <source>there is no condition saying when to stop reminding</source>
        <translation>es gibt keine Bedingung, die sagt, wann das Erinnern aufhört</translation>
    </message>
    <message>
        <source>how often to remind is missing</source>
        <translation>es fehlt, wie oft erinnert werden soll</translation>
    </message>
    <message>
        <source>Again every %1 until %2.</source>
        <translation>Alle %1 noch einmal, bis gilt: %2.</translation>
    </message>
    <message>
        <source>I do not remember the house as far back as %1.</source>
        <translation>So weit zurück (%1) erinnere ich mich nicht an das Haus.</translation>
    </message>
    <message>
        <source>%1 has not come yet: choose a time before now (%2).</source>
        <translation>%1 ist noch nicht gekommen: Wählen Sie eine Zeit vor jetzt (%2).</translation>
    </message>
    <message>
        <source>it had not done it yet for this occasion</source>
        <translation>es hatte es bei diesem Anlass noch nicht getan</translation>
    </message>
    <message>
        <source>it had already done it for this occasion (it does it again once the occasion is over)</source>
        <translation>es hatte es bei diesem Anlass schon getan (es tut es wieder, wenn der Anlass vorbei ist)</translation>
    </message>
    <message>
        <source>it had already done it for this occasion</source>
        <translation>es hatte es bei diesem Anlass schon getan</translation>
    </message>
    <message>
        <source>At %1 everything it waits for was true, so it could run.</source>
        <translation>Um %1 war alles erfüllt, worauf es wartet, also konnte es laufen.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>At %1 it did not run because: %2.</source>
        <translation>Um %1 lief es nicht, weil: %2.</translation>
    </message>
    <message>
        <source>At %1 you had not taught me %2 yet.</source>
        <translation>Um %1 hatten Sie mir %2 noch nicht beigebracht.</translation>
    </message>
    <message>
        <source>%1 has no behaviour of its own to look at.</source>
        <translation>%1 hat kein eigenes Verhalten, das man ansehen könnte.</translation>
    </message>
    <message>
        <source>it was not so that %1</source>
        <translation>nicht erfüllt: %1</translation>
    </message>
    <message>
        <source>there is no file name to save to</source>
        <translation>es gibt keinen Dateinamen zum Speichern</translation>
    </message>
    <message>
        <source>“%1” could not be written (%2). Choose a folder you may write to.</source>
        <translation>„%1“ konnte nicht geschrieben werden (%2). Wählen Sie einen Ordner, in den Sie schreiben dürfen.</translation>
    </message>
    <message>
        <source>“%1” could not be written completely (%2); nothing was changed.</source>
        <translation>„%1“ konnte nicht vollständig geschrieben werden (%2); nichts wurde geändert.</translation>
    </message>
    <message>
        <source>the behaviour&apos;s name</source>
        <translation>der Name der Aufgabe</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1: it is not a place the robot may stand</source>
        <translation>der Roboter kann nicht zu %1 fahren: Dort darf der Roboter nicht stehen</translation>
    </message>
    <message>
        <source>the skill&apos;s name</source>
        <translation>der Name der Fähigkeit</translation>
    </message>
    <message>
        <source>the days of the reminder must be from Monday to Sunday</source>
        <translation>die Tage der Erinnerung müssen zwischen Montag und Sonntag liegen</translation>
    </message>
    <message>
        <source>how long it must last can be at most a year</source>
        <translation>wie lange es andauern muss, kann höchstens ein Jahr sein</translation>
    </message>
    <message>
        <source>how often to repeat can be at most once a year</source>
        <translation>der Abstand zum Wiederholen kann höchstens ein Jahr sein</translation>
    </message>
    <message>
        <source>how often to remind can be at most once a year</source>
        <translation>der Abstand zum Erinnern kann höchstens ein Jahr sein</translation>
    </message>
    <message>
        <source>%1 is empty: please type a few words</source>
        <translation>%1 ist leer: Bitte schreiben Sie ein paar Worte</translation>
    </message>
    <message>
        <source>%1 is too long (%2 letters): please use at most %3</source>
        <translation>%1 ist zu lang (%2 Zeichen): Bitte verwenden Sie höchstens %3</translation>
    </message>
    <message>
        <source>%1 has a character that cannot be shown (such as a NUL or a control character): please type it again</source>
        <translation>%1 enthält ein Zeichen, das sich nicht anzeigen lässt (etwa ein NUL- oder Steuerzeichen): Bitte geben Sie es noch einmal ein</translation>
    </message>
    <message>
        <source>the words to say are too long (%1 letters): please use at most %2</source>
        <translation>die Worte sind zu lang (%1 Zeichen): Bitte verwenden Sie höchstens %2</translation>
    </message>
    <message>
        <source>the words to say have a character that cannot be said (such as a NUL or a control character): please type them again</source>
        <translation>die Worte enthalten ein Zeichen, das sich nicht sagen lässt (etwa ein NUL- oder Steuerzeichen): Bitte geben Sie sie noch einmal ein</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its conditions is missing</source>
        <translation>das Verhalten %1 konnte nicht angelegt werden: eine seiner Bedingungen fehlt</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its steps is missing</source>
        <translation>das Verhalten %1 konnte nicht angelegt werden: einer seiner Schritte fehlt</translation>
    </message>
    <message>
        <source>skills may run other skills at most %1 deep, but %2 … goes %3 deep</source>
        <translation>Fähigkeiten dürfen andere Fähigkeiten höchstens %1 Ebenen tief ausführen, aber %2 … geht %3 Ebenen tief</translation>
    </message>
    <message>
        <source>there are two skills called %1</source>
        <translation>es gibt zwei Fähigkeiten namens %1</translation>
    </message>
    <message>
        <source>%1 has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type it again</source>
        <translation>%1 enthält ein unsichtbares Zeichen oder eines, das die Schreibrichtung umkehrt (etwa ein Leerzeichen ohne Breite oder eine Rechts-nach-links-Umkehrung): bitte geben Sie es neu ein</translation>
    </message>
    <message>
        <source>the words to say have an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type them again</source>
        <translation>die zu sprechenden Worte enthalten ein unsichtbares Zeichen oder eines, das die Schreibrichtung umkehrt (etwa ein Leerzeichen ohne Breite oder eine Rechts-nach-links-Umkehrung): bitte geben Sie sie neu ein</translation>
    </message>
    <message>
        <source>“%1” is being tested</source>
        <translation>„%1“ wird getestet</translation>
    </message>
    <message>
        <source>the sensor %1</source>
        <translation>der Sensor %1</translation>
    </message>
    <message>
        <source>the place %1</source>
        <translation>der Ort %1</translation>
    </message>
    <message>
        <source>the room %1</source>
        <translation>der Raum %1</translation>
    </message>
    <message>
        <source>the skill %1</source>
        <translation>die Fähigkeit %1</translation>
    </message>
    <message>
        <source>%1 (used by %2)</source>
        <translation>%1 (verwendet von %2)</translation>
    </message>
    <message>
        <source>it failed</source>
        <translation>es ist fehlgeschlagen</translation>
    </message>
    <message>
        <source>OK, I&apos;ve done it</source>
        <translation>OK, habe ich gemacht</translation>
    </message>
    <message>
        <source>Not now</source>
        <translation>Jetzt nicht</translation>
    </message>
    <message>
        <source>Does not say %1 again: it was answered “%2”.</source>
        <translation>Sagt %1 nicht noch einmal: die Antwort war „%2“.</translation>
    </message>
    <message>
        <source>Notes the answer “%1” to %2: it is said again as taught.</source>
        <translation>Merkt sich die Antwort „%1“ auf %2: es wird wie beigebracht noch einmal gesagt.</translation>
    </message>
</context>
<context>
    <name>ts::Conditions</name>
    <message>
        <source>“%1”</source>
        <comment>quotation marks around a name or words</comment>
        <translation>„%1“</translation>
    </message>
    <message>
        <source>%1 has been %2 for more than %3</source>
        <translation>%1 ist seit mehr als %3 %2</translation>
    </message>
    <message>
        <source>either %1</source>
        <translation>entweder %1</translation>
    </message>
    <message>
        <source>, or </source>
        <translation>, oder </translation>
    </message>
    <message>
        <source>%1 is not %2</source>
        <translation>%1 ist nicht %2</translation>
    </message>
    <message>
        <source>it is not so that %1</source>
        <translation>es gilt nicht: %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>not %1</source>
        <translation>nicht %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>über %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>unter %1</translation>
    </message>
    <message>
        <source>%1 is %2</source>
        <translation>%1 ist %2</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>die Person</translation>
    </message>
    <message>
        <source>not </source>
        <translation>nicht </translation>
    </message>
    <message>
        <source>the morning</source>
        <translation>Morgen</translation>
    </message>
    <message>
        <source>the afternoon</source>
        <translation>Nachmittag</translation>
    </message>
    <message>
        <source>the evening</source>
        <translation>Abend</translation>
    </message>
    <message>
        <source>night</source>
        <translation>Nacht</translation>
    </message>
    <message>
        <source>it is %1</source>
        <translation>es ist %1</translation>
    </message>
    <message>
        <source>it is after %1</source>
        <translation>es ist nach %1</translation>
    </message>
    <message>
        <source>it is before %1</source>
        <translation>es ist vor %1</translation>
    </message>
    <message>
        <source>it is between %1 and %2</source>
        <translation>es ist zwischen %1 und %2</translation>
    </message>
    <message>
        <source>it is %1 (%2 to %3)</source>
        <translation>es ist %1 (%2 bis %3)</translation>
    </message>
    <message>
        <source>it is a %1</source>
        <translation>es ist %1</translation>
    </message>
    <message>
        <source>it is a %1 or %2</source>
        <translation>es ist %1 oder %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>it is any day from %1</source>
        <translation>es ist ein beliebiger Tag ab %1</translation>
    </message>
    <message>
        <source>it is one of every %1 days, counting from %2</source>
        <translation>es ist jeder %1. Tag, gezählt ab %2</translation>
    </message>
    <message>
        <source>the robot</source>
        <translation>der Roboter</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>im Raum %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>am Platz %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray</source>
        <translation>das Tablett des Roboters</translation>
    </message>
    <message>
        <source>raised</source>
        <comment>the tray</comment>
        <translation>oben</translation>
    </message>
    <message>
        <source>lowered</source>
        <comment>the tray</comment>
        <translation>unten</translation>
    </message>
    <message>
        <source>full</source>
        <comment>the tray</comment>
        <translation>voll</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>the tray</comment>
        <translation>leer</translation>
    </message>
    <message>
        <source>%1 was %2 within the last %3</source>
        <translation>%1 war innerhalb der letzten %3 %2</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>nirgends</translation>
    </message>
    <message>
        <source>on the tray</source>
        <translation>auf dem Tablett</translation>
    </message>
    <message>
        <source>with the person</source>
        <translation>bei der Person</translation>
    </message>
</context>
<context>
    <name>ts::Learning</name>
    <message>
        <source>The saved model is damaged: its sensors do not match its rules.</source>
        <translation>Das gespeicherte Modell ist beschädigt: Seine Sensoren passen nicht zu seinen Regeln.</translation>
    </message>
    <message>
        <source>That activity no longer exists.</source>
        <translation>Diese Tätigkeit gibt es nicht mehr.</translation>
    </message>
    <message>
        <source>Nothing has been recorded yet. Please show me &quot;%1&quot; first.</source>
        <translation>Es wurde noch nichts aufgenommen. Bitte zeigen Sie mir zuerst „%1“.</translation>
    </message>
    <message>
        <source>There is no recording of &quot;%1&quot; yet. Please show it to me first.</source>
        <translation>Von „%1“ gibt es noch keine Aufnahme. Bitte zeigen Sie es mir zuerst.</translation>
    </message>
    <message>
        <source>Everything recorded so far is &quot;%1&quot;, so there is nothing to tell it apart from. Please also record what you are NOT doing, or another activity.</source>
        <translation>Alles bisher Aufgenommene ist „%1“; es gibt also nichts, wovon ich es unterscheiden könnte. Bitte nehmen Sie auch auf, was Sie NICHT tun, oder eine andere Tätigkeit.</translation>
    </message>
    <message>
        <source>This activity has not been learnt yet.</source>
        <translation>Diese Tätigkeit wurde noch nicht gelernt.</translation>
    </message>
    <message>
        <source>The saved model is damaged and cannot be read; please train it again.</source>
        <translation>Das gespeicherte Modell ist beschädigt und kann nicht gelesen werden; bitte lassen Sie mich neu lernen.</translation>
    </message>
    <message>
        <source>Please give the activity a name, such as &quot;Preparing food&quot;.</source>
        <translation>Bitte geben Sie der Tätigkeit einen Namen, etwa „Essen zubereiten“.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot;. Please choose another name.</source>
        <translation>Es gibt schon eine Tätigkeit namens „%1“. Bitte wählen Sie einen anderen Namen.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is already the name of a sensor. Please choose another name.</source>
        <translation>„%1“ ist schon der Name eines Sensors. Bitte wählen Sie einen anderen Namen.</translation>
    </message>
    <message>
        <source>The activity to put &quot;%1&quot; inside no longer exists.</source>
        <translation>Die Tätigkeit, in die „%1“ gehören soll, gibt es nicht mehr.</translation>
    </message>
    <message>
        <source>Activities can be nested only three levels deep; &quot;%1&quot; would be a fourth level.</source>
        <translation>Tätigkeiten lassen sich nur drei Ebenen tief ineinanderschachteln; „%1“ wäre die vierte Ebene.</translation>
    </message>
    <message>
        <source>There is no room for another activity; please delete one you no longer need.</source>
        <translation>Für eine weitere Tätigkeit ist kein Platz; bitte löschen Sie eine, die Sie nicht mehr brauchen.</translation>
    </message>
    <message>
        <source>A recording is already running; finish it first.</source>
        <translation>Es läuft schon eine Aufnahme; beenden Sie sie bitte zuerst.</translation>
    </message>
    <message>
        <source>What I am not doing</source>
        <translation>Was ich nicht tue</translation>
    </message>
    <message>
        <source>Start showing me the main activity first.</source>
        <translation>Zeigen Sie mir zuerst die Haupttätigkeit.</translation>
    </message>
    <message>
        <source>A recording of what you are not doing cannot have a sub-activity.</source>
        <translation>Eine Aufnahme dessen, was Sie nicht tun, kann keine Untertätigkeit haben.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot; that is not part of &quot;%2&quot;. Please choose another name.</source>
        <translation>Es gibt schon eine Tätigkeit namens „%1“, die nicht zu „%2“ gehört. Bitte wählen Sie einen anderen Namen.</translation>
    </message>
    <message>
        <source>Nothing is being recorded.</source>
        <translation>Es wird gerade nichts aufgenommen.</translation>
    </message>
    <message>
        <source>Nothing was recorded: the recording ended before any moment was stored. Please start again and carry on for a little while.</source>
        <translation>Es wurde nichts aufgenommen: Die Aufnahme endete, bevor ein Augenblick gespeichert war. Bitte beginnen Sie noch einmal und machen Sie eine Weile weiter.</translation>
    </message>
    <message>
        <source>Please give the recording a name.</source>
        <translation>Bitte geben Sie der Aufnahme einen Namen.</translation>
    </message>
    <message>
        <source>That recording no longer exists.</source>
        <translation>Diese Aufnahme gibt es nicht mehr.</translation>
    </message>
    <message>
        <source>This recording is still running; finish it first.</source>
        <translation>Diese Aufnahme läuft noch; beenden Sie sie bitte zuerst.</translation>
    </message>
    <message>
        <source>ALWAYS %1 [%2%]</source>
        <comment>a rule without conditions</comment>
        <translation>IMMER %1 [%2%]</translation>
    </message>
    <message>
        <source>IF %1 THEN %2 [%3%]</source>
        <comment>a learnt rule</comment>
        <translation>WENN %1 DANN %2 [%3%]</translation>
    </message>
    <message>
        <source> AND </source>
        <comment>between the conditions of a rule</comment>
        <translation> UND </translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Dieser Name ist zu lang (%1 Zeichen). Bitte nehmen Sie ein paar Worte, höchstens %2 Zeichen.</translation>
    </message>
    <message>
        <source>That name has a character that cannot be shown (such as a NUL or a control character). Please type it again.</source>
        <translation>Dieser Name enthält ein Zeichen, das sich nicht anzeigen lässt (etwa ein NUL- oder Steuerzeichen). Bitte geben Sie ihn noch einmal ein.</translation>
    </message>
    <message>
        <source>That name has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override). Please type it again.</source>
        <translation>Dieser Name enthält ein unsichtbares Zeichen oder eines, das die Schreibrichtung umkehrt (etwa ein Leerzeichen ohne Breite oder eine Rechts-nach-links-Umkehrung). Bitte geben Sie ihn neu ein.</translation>
    </message>
    <message>
        <source>not %1</source>
        <comment>the other class of an activity&apos;s model: not that activity</comment>
        <translation>nicht %1</translation>
    </message>
    <message>
        <source>OTHERWISE %1 [%2%]</source>
        <comment>when no learnt rule fits</comment>
        <translation>SONST %1 [%2%]</translation>
    </message>
    <message>
        <source>The check was stopped.</source>
        <translation>Die Prüfung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I can check myself on one demonstration while learning from the others.</source>
        <translation>„%1“: Ich kann noch nicht sagen, wie gut ich es erkenne. Bitte zeigen Sie es mir noch einmal: Dann kann ich mich an einer Vorführung prüfen, während ich aus den anderen lerne.</translation>
    </message>
    <message>
        <source>I recognised it every time on what you showed me.</source>
        <translation>Ich habe es in dem, was Sie mir gezeigt haben, jedes Mal erkannt.</translation>
    </message>
    <message>
        <source>I did not recognise it on what you showed me. Please show me more of it.</source>
        <translation>Ich habe es in dem, was Sie mir gezeigt haben, nicht erkannt. Bitte zeigen Sie mir mehr davon.</translation>
    </message>
    <message>
        <source>I hardly ever recognised it on what you showed me. Please show me more of it.</source>
        <translation>Ich habe es in dem, was Sie mir gezeigt haben, fast nie erkannt. Bitte zeigen Sie mir mehr davon.</translation>
    </message>
    <message>
        <source>I recognised it nearly every time on what you showed me.</source>
        <translation>Ich habe es in dem, was Sie mir gezeigt haben, fast jedes Mal erkannt.</translation>
    </message>
    <message>
        <source>I recognised it 1 time in 10 on what you showed me.</source>
        <translation>Ich habe es in dem, was Sie mir gezeigt haben, 1 von 10 Malen erkannt.</translation>
    </message>
    <message>
        <source>I recognised it %1 times in 10 on what you showed me.</source>
        <translation>Ich habe es in dem, was Sie mir gezeigt haben, %1 von 10 Malen erkannt.</translation>
    </message>
    <message>
        <source>I often confuse it with “%1”.</source>
        <translation>Ich verwechsle es oft mit „%1“.</translation>
    </message>
    <message>
        <source>I also thought it was happening 1 time in 10 when you were doing something else.</source>
        <translation>Ich dachte auch 1 von 10 Malen, dass es geschieht, während Sie etwas anderes taten.</translation>
    </message>
    <message>
        <source>I also thought it was happening %1 times in 10 when you were doing something else.</source>
        <translation>Ich dachte auch %1 von 10 Malen, dass es geschieht, während Sie etwas anderes taten.</translation>
    </message>
    <message>
        <source>“%1”: %2</source>
        <translation>„%1“: %2</translation>
    </message>
</context>
<context>
    <name>ts::Planning</name>
    <message>
        <source>I was already at the ?destination</source>
        <translation>ich schon bei ?destination war</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are beside it</source>
        <translation>mein Arm ?object nicht aufnehmen kann und Sie daneben sind</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are in the room where it is</source>
        <translation>mein Arm ?object nicht aufnehmen kann und Sie im selben Raum sind</translation>
    </message>
    <message>
        <source>my arm cannot put the ?object down, so you take it from my tray at the ?destination</source>
        <translation>mein Arm ?object nicht abstellen kann; Sie nehmen ?object bei ?destination von meinem Tablett</translation>
    </message>
    <message>
        <source>my tray was full</source>
        <translation>mein Tablett voll war</translation>
    </message>
    <message>
        <source>nothing I can pick up is left at the ?surface</source>
        <translation>bei ?surface nichts mehr liegt, was ich aufnehmen kann</translation>
    </message>
    <message>
        <source>the ?object can wait for you at the ?table</source>
        <translation>?object bei ?table auf Sie warten kann</translation>
    </message>
    <message>
        <source>the ?object goes to the ?destination</source>
        <translation>?object zu ?destination gehört</translation>
    </message>
    <message>
        <source>the ?object is already at the ?destination</source>
        <translation>?object schon bei ?destination ist</translation>
    </message>
    <message>
        <source>the ?object is to be carried to the ?table on my tray</source>
        <translation>?object auf meinem Tablett zu ?table getragen werden soll</translation>
    </message>
    <message>
        <source>the ?object was already on my tray</source>
        <translation>?object schon auf meinem Tablett war</translation>
    </message>
    <message>
        <source>the ?object was at the ?place</source>
        <translation>?object bei ?place war</translation>
    </message>
    <message>
        <source>the ?object was here at the ?place</source>
        <translation>?object hier bei ?place war</translation>
    </message>
    <message>
        <source>the ?object was on my tray</source>
        <translation>?object auf meinem Tablett war</translation>
    </message>
    <message>
        <source>the ?object was still at the ?surface</source>
        <translation>?object noch bei ?surface war</translation>
    </message>
    <message>
        <source>you already have the ?object</source>
        <translation>Sie ?object schon haben</translation>
    </message>
    <message>
        <source>you asked for the ?object and you are here</source>
        <translation>Sie um ?object gebeten haben und hier sind</translation>
    </message>
    <message>
        <source>you asked for the ?object at the ?destination</source>
        <translation>Sie um ?object bei ?destination gebeten haben</translation>
    </message>
    <message>
        <source>you asked for the ?object</source>
        <translation>Sie um ?object gebeten haben</translation>
    </message>
    <message>
        <source>I cannot carry the ?object to the ?table</source>
        <translation>ich kann ?object nicht zu ?table tragen</translation>
    </message>
    <message>
        <source>I cannot clear the ?surface</source>
        <translation>ich kann ?surface nicht abräumen</translation>
    </message>
    <message>
        <source>I cannot hand you the ?object</source>
        <translation>ich kann Ihnen ?object nicht reichen</translation>
    </message>
    <message>
        <source>I cannot put the ?object at the ?destination</source>
        <translation>ich kann ?object nicht bei ?destination abstellen</translation>
    </message>
    <message>
        <source>I cannot take the ?object to the ?destination</source>
        <translation>ich kann ?object nicht zu ?destination bringen</translation>
    </message>
    <message>
        <source>the ?object is not anywhere I can reach</source>
        <translation>?object ist nirgends, wo ich hinkomme</translation>
    </message>
</context>
<context>
    <name>ts::Simulation</name>
    <message>
        <source>Sensor %1 is not something that can be switched.</source>
        <translation>Sensor %1 lässt sich nicht schalten.</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>steht</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>geht</translation>
    </message>
    <message>
        <source>sitting</source>
        <translation>sitzt</translation>
    </message>
    <message>
        <source>lying down</source>
        <translation>liegt</translation>
    </message>
    <message>
        <source>The person cannot get to %1: it is inside a wall or furniture.</source>
        <translation>Die Person kann nicht zu %1 gelangen: Die Stelle liegt in einer Wand oder in einem Möbelstück.</translation>
    </message>
    <message>
        <source>The person cannot get to %1 from where they are.</source>
        <translation>Die Person kann von ihrem Standort aus nicht zu %1 gelangen.</translation>
    </message>
    <message>
        <source>A new movement replaced it.</source>
        <translation>Eine neue Bewegung hat sie ersetzt.</translation>
    </message>
    <message>
        <source>A new tray command replaced it.</source>
        <translation>Ein neuer Tablett-Befehl hat ihn ersetzt.</translation>
    </message>
    <message>
        <source>The robot started saying something else.</source>
        <translation>Der Roboter hat angefangen, etwas anderes zu sagen.</translation>
    </message>
    <message>
        <source>There is nothing to say.</source>
        <translation>Es gibt nichts zu sagen.</translation>
    </message>
    <message>
        <source>There is no such command.</source>
        <translation>Diesen Befehl gibt es nicht.</translation>
    </message>
    <message>
        <source>It was cancelled.</source>
        <translation>Es wurde abgebrochen.</translation>
    </message>
    <message>
        <source>There is no place %1 in this house.</source>
        <translation>Einen Ort %1 gibt es in diesem Haus nicht.</translation>
    </message>
    <message>
        <source>The robot cannot go to “%1”: it is a place for the person only.</source>
        <translation>Der Roboter kann nicht zu „%1“ fahren: Dieser Ort ist nur für die Person.</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>die Person</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time: the way was blocked.</source>
        <translation>Der Roboter konnte %1 nicht rechtzeitig erreichen: Der Weg war versperrt.</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time.</source>
        <translation>Der Roboter konnte %1 nicht rechtzeitig erreichen.</translation>
    </message>
    <message>
        <source>it is too close to furniture or a wall for the robot to stand there</source>
        <translation>die Stelle ist zu nah an Möbeln oder einer Wand, als dass der Roboter dort stehen könnte</translation>
    </message>
    <message>
        <source>the robot is stuck where it is</source>
        <translation>der Roboter steckt fest</translation>
    </message>
    <message>
        <source>there is no way there wide enough for the robot</source>
        <translation>es gibt keinen Weg dorthin, der für den Roboter breit genug ist</translation>
    </message>
    <message>
        <source>The robot cannot reach %1: %2.</source>
        <translation>Der Roboter kann %1 nicht erreichen: %2.</translation>
    </message>
    <message>
        <source>Speaking</source>
        <translation>Spricht</translation>
    </message>
    <message>
        <source>Waiting for something to do</source>
        <translation>Wartet auf eine Aufgabe</translation>
    </message>
    <message>
        <source>Waiting: the way to %1 is blocked</source>
        <translation>Wartet: Der Weg zu %1 ist versperrt</translation>
    </message>
    <message>
        <source>Turning to face the person</source>
        <translation>Dreht sich zur Person</translation>
    </message>
    <message>
        <source>Arriving at %1</source>
        <translation>Kommt bei %1 an</translation>
    </message>
    <message>
        <source>Coming to the person</source>
        <translation>Kommt zur Person</translation>
    </message>
    <message>
        <source>Going to %1</source>
        <translation>Fährt zu %1</translation>
    </message>
    <message>
        <source>There is nothing to switch there.</source>
        <translation>Dort gibt es nichts zu schalten.</translation>
    </message>
    <message>
        <source>This robot cannot ask questions.</source>
        <translation>Dieser Roboter kann keine Fragen stellen.</translation>
    </message>
    <message>
        <source>The robot started another movement.</source>
        <translation>Der Roboter hat eine andere Bewegung begonnen.</translation>
    </message>
    <message>
        <source>The robot asked something else.</source>
        <translation>Der Roboter hat etwas anderes gefragt.</translation>
    </message>
    <message>
        <source>This is not a signal.</source>
        <translation>Das ist kein Signal.</translation>
    </message>
    <message>
        <source>The robot is not asking anything.</source>
        <translation>Der Roboter fragt gerade nichts.</translation>
    </message>
    <message>
        <source>There is no answer %1: the robot offers %2.</source>
        <translation>Es gibt keine Antwort %1: Der Roboter bietet %2 an.</translation>
    </message>
    <message>
        <source>This is the real house: I only show its things. Switch the %1 itself.</source>
        <translation>Das ist das echte Haus: Ich zeige seine Dinge nur. Schalten Sie %1 selbst.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot sit them down.</source>
        <translation>Das ist das echte Haus: Die Person wird nicht simuliert, ich kann sie also nicht hinsetzen.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot walk them.</source>
        <translation>Das ist das echte Haus: Die Person wird nicht simuliert, ich kann sie also nicht gehen lassen.</translation>
    </message>
    <message>
        <source>it is on my tray</source>
        <translation>es ist auf meinem Tablett</translation>
    </message>
    <message>
        <source>you have it</source>
        <translation>Sie haben es</translation>
    </message>
    <message>
        <source>it is at the %1</source>
        <translation>es ist bei %1</translation>
    </message>
    <message>
        <source>nobody knows where it is</source>
        <translation>niemand weiß, wo es ist</translation>
    </message>
    <message>
        <source>there is no such object in the house</source>
        <translation>einen solchen Gegenstand gibt es im Haus nicht</translation>
    </message>
    <message>
        <source>my arm cannot pick up the %1</source>
        <translation>mein Arm kann %1 nicht greifen</translation>
    </message>
    <message>
        <source>the %1 is not here: %2</source>
        <translation>%1 ist nicht hier: %2</translation>
    </message>
    <message>
        <source>my tray is full</source>
        <translation>mein Tablett ist voll</translation>
    </message>
    <message>
        <source>the %1 is not on my tray</source>
        <translation>%1 ist nicht auf meinem Tablett</translation>
    </message>
    <message>
        <source>I am not at a place where I can put it down</source>
        <translation>ich bin an keinem Ort, an dem ich es abstellen kann</translation>
    </message>
    <message>
        <source>my arm cannot lift the %1 off the tray</source>
        <translation>mein Arm kann %1 nicht vom Tablett heben</translation>
    </message>
    <message>
        <source>Here is the %1.</source>
        <translation>Ich bringe Ihnen %1.</translation>
    </message>
    <message>
        <source>Please put the %1 on my tray.</source>
        <translation>Bitte stellen Sie %1 auf mein Tablett.</translation>
    </message>
    <message>
        <source>you did not take the %1</source>
        <translation>Sie haben %1 nicht genommen</translation>
    </message>
    <message>
        <source>nobody put the %1 on my tray</source>
        <translation>niemand hat %1 auf mein Tablett gestellt</translation>
    </message>
    <message>
        <source>there is no object %1 in the house</source>
        <translation>es gibt keinen Gegenstand %1 im Haus</translation>
    </message>
    <message>
        <source>you already hold the %1</source>
        <translation>Sie halten %1 schon</translation>
    </message>
    <message>
        <source>the robot&apos;s tray is full</source>
        <translation>das Tablett des Roboters ist voll</translation>
    </message>
    <message>
        <source>there is no place %1 in the house</source>
        <translation>es gibt keinen Ort %1 im Haus</translation>
    </message>
    <message>
        <source>On my screen:</source>
        <translation>Auf meinem Bildschirm:</translation>
    </message>
    <message>
        <source>%1 is not holding anything.</source>
        <translation>%1 hält nichts in der Hand.</translation>
    </message>
    <message>
        <source>Things can be put down on a table, a worktop, a desk or a shelf.</source>
        <translation>Dinge können auf einem Tisch, einer Arbeitsplatte, einem Schreibtisch oder einem Regal abgestellt werden.</translation>
    </message>
    <message>
        <source>This robot has no arm for objects.</source>
        <translation>Dieser Roboter hat keinen Arm für Gegenstände.</translation>
    </message>
</context>
<context>
    <name>ts::Skills</name>
    <message>
        <source>come to me</source>
        <translation>zu mir kommen</translation>
    </message>
    <message>
        <source>lower the tray if it is empty</source>
        <translation>das Tablett senken, wenn es leer ist</translation>
    </message>
</context>
<context>
    <name>ts::Store</name>
    <message>
        <source>removing the oldest pictures of the history</source>
        <translation>die ältesten Bilder des Verlaufs entfernen</translation>
    </message>
    <message>
        <source>noting whether the message to %1 was delivered</source>
        <translation>festhalten, ob die Nachricht an %1 zugestellt wurde</translation>
    </message>
    <message>
        <source>writing the history</source>
        <translation>den Verlauf schreiben</translation>
    </message>
    <message>
        <source>removing an activity made for a recording that did not start</source>
        <translation>eine Aktivität entfernen, die für eine nicht begonnene Aufnahme angelegt wurde</translation>
    </message>
    <message>
        <source>removing an empty recording</source>
        <translation>eine leere Aufnahme entfernen</translation>
    </message>
    <message>
        <source>removing an activity made for an empty recording</source>
        <translation>eine Aktivität entfernen, die für eine leere Aufnahme angelegt wurde</translation>
    </message>
    <message>
        <source>recording what the person shows</source>
        <translation>aufnehmen, was die Person zeigt</translation>
    </message>
    <message>
        <source>saving sensor %1</source>
        <translation>Sensor %1 speichern</translation>
    </message>
    <message>
        <source>loading the behaviours again</source>
        <translation>die Verhaltensweisen neu laden</translation>
    </message>
    <message>
        <source>saving the house&apos;s time</source>
        <translation>die Uhrzeit des Hauses speichern</translation>
    </message>
    <message>
        <source>recognising the activities</source>
        <translation>die Aktivitäten erkennen</translation>
    </message>
    <message>
        <source>preparing the database</source>
        <translation>die Datenbank vorbereiten</translation>
    </message>
    <message>
        <source>undoing a change that failed</source>
        <translation>eine fehlgeschlagene Änderung rückgängig machen</translation>
    </message>
    <message>
        <source>thinning the old sensor log</source>
        <translation>das alte Sensorprotokoll ausdünnen</translation>
    </message>
    <message>
        <source>saving the sensor changes that waited for a busy database</source>
        <translation>die Sensoränderungen speichern, die auf eine belegte Datenbank warteten</translation>
    </message>
    <message>
        <source>reading the sensors again after a change was undone</source>
        <translation>die Sensoren nach einer rückgängig gemachten Änderung neu lesen</translation>
    </message>
    <message>
        <source>switching off the appliances whose time is up</source>
        <translation>die Geräte ausschalten, deren Zeit abgelaufen ist</translation>
    </message>
    <message>
        <source>The house&apos;s places could not be read: %1</source>
        <translation>Die Orte des Hauses konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The house&apos;s sensors could not be read: %1</source>
        <translation>Die Sensoren des Hauses konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>sending sensor %1 to the home&apos;s broker</source>
        <translation>Senden von Sensor %1 an den MQTT-Server des Hauses</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is going offline</source>
        <translation>Meldung an den MQTT-Server, dass das Haus offline geht</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is online</source>
        <translation>Meldung an den MQTT-Server, dass das Haus online ist</translation>
    </message>
    <message>
        <source>telling the robot to stop</source>
        <translation>Anweisung an den Roboter, anzuhalten</translation>
    </message>
    <message>
        <source>passing on the robot&apos;s command</source>
        <translation>Weitergabe des Roboterbefehls</translation>
    </message>
</context>
<context>
    <name>ts::Time</name>
    <message>
        <source>Monday</source>
        <translation>Montag</translation>
    </message>
    <message>
        <source>Tuesday</source>
        <translation>Dienstag</translation>
    </message>
    <message>
        <source>Wednesday</source>
        <translation>Mittwoch</translation>
    </message>
    <message>
        <source>Thursday</source>
        <translation>Donnerstag</translation>
    </message>
    <message>
        <source>Friday</source>
        <translation>Freitag</translation>
    </message>
    <message>
        <source>Saturday</source>
        <translation>Samstag</translation>
    </message>
    <message>
        <source>Sunday</source>
        <translation>Sonntag</translation>
    </message>
    <message>
        <source>Mondays</source>
        <translation>montags</translation>
    </message>
    <message>
        <source>Tuesdays</source>
        <translation>dienstags</translation>
    </message>
    <message>
        <source>Wednesdays</source>
        <translation>mittwochs</translation>
    </message>
    <message>
        <source>Thursdays</source>
        <translation>donnerstags</translation>
    </message>
    <message>
        <source>Fridays</source>
        <translation>freitags</translation>
    </message>
    <message>
        <source>Saturdays</source>
        <translation>samstags</translation>
    </message>
    <message>
        <source>Sundays</source>
        <translation>sonntags</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 und %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>1 second</source>
        <translation>1 Sekunde</translation>
    </message>
    <message>
        <source>%1 seconds</source>
        <translation>%1 Sekunden</translation>
    </message>
    <message>
        <source>1 minute</source>
        <translation>1 Minute</translation>
    </message>
    <message>
        <source>%1 minutes</source>
        <translation>%1 Minuten</translation>
    </message>
    <message>
        <source>1 hour</source>
        <translation>1 Stunde</translation>
    </message>
    <message>
        <source>%1 hours</source>
        <translation>%1 Stunden</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 Tag</translation>
    </message>
    <message>
        <source>%1 days</source>
        <translation>%1 Tage</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>hours and minutes: 2 hours 30 minutes</comment>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>This house was last run until %1, later than the start, %2: time has moved backwards, so what happened after %2 is ignored.</source>
        <translation>Dieses Haus lief zuletzt bis %1, später als der Beginn, %2: Die Zeit ist zurückgegangen, daher wird ignoriert, was nach %2 geschah.</translation>
    </message>
</context>
<context>
    <name>ts::Values</name>
    <message>
        <source>On</source>
        <translation>an</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>offen</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>besetzt</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>in Betrieb</translation>
    </message>
    <message>
        <source>Flushing</source>
        <translation>am Spülen</translation>
    </message>
    <message>
        <source>Ringing</source>
        <translation>am Klingeln</translation>
    </message>
    <message>
        <source>Raised</source>
        <translation>oben</translation>
    </message>
    <message>
        <source>Lowered</source>
        <translation>unten</translation>
    </message>
    <message>
        <source>Full</source>
        <translation>voll</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>leer</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>No</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>True</source>
        <translation>wahr</translation>
    </message>
    <message>
        <source>False</source>
        <translation>falsch</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourFiles</name>
    <message>
        <source>The behaviours could not be exported: %1</source>
        <translation>Das Verhalten konnte nicht exportiert werden: %1</translation>
    </message>
    <message>
        <source>The behaviours could not be written to %1: %2</source>
        <translation>Das Verhalten konnte nicht in %1 geschrieben werden: %2</translation>
    </message>
    <message>
        <source>The behaviours were saved in %1.</source>
        <translation>Das Verhalten wurde in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Nothing was imported: %1</source>
        <translation>Es wurde nichts importiert: %1</translation>
    </message>
    <message>
        <source>Nothing was imported: this house lacks what these behaviours use:
%1</source>
        <translation>Es wurde nichts importiert: Diesem Haus fehlt, was dieses Verhalten braucht:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n behaviour(s) and skill(s) from %1.</source>
        <translation>
            <numerusform>%n Verhalten oder Fähigkeit aus %1 importiert.</numerusform>
            <numerusform>%n Verhaltensweisen und Fähigkeiten aus %1 importiert.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation>An: Das tue ich. Klicken Sie, um es auszuschalten.</translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation>Aus: Das tue ich zurzeit nicht. Klicken Sie, um es einzuschalten.</translation>
    </message>
    <message>
        <source>on</source>
        <translation>an</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>On</source>
        <translation>An</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>What I do</source>
        <translation>Was ich tue</translation>
    </message>
    <message>
        <source>I cannot use this behaviour any more: %1</source>
        <translation>Ich kann dieses Verhalten nicht mehr verwenden: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation>Was ich gelernt habe</translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation>Mir wurde noch nichts beigebracht. Drücken Sie „Bringen Sie mir etwas Neues bei“, um anzufangen.</translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation>&amp;Ändern</translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation>Die gewählte Aufgabe zum Ändern öffnen</translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation>&amp;Jetzt ausprobieren</translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation>Ich erledige die gewählte Aufgabe jetzt im Haus, damit Sie zusehen können</translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation>Ver&amp;gessen</translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation>Ich höre mit der gewählten Aufgabe auf und vergesse sie</translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation>Vergessen?</translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation>Soll ich „%1“ vergessen? Ich tue es dann nicht mehr, und es lässt sich nicht zurückholen.</translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation>Ich habe „%1“ vergessen.</translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation>Schauen Sie ins Haus: Ich erledige jetzt „%1“.</translation>
    </message>
    <message>
        <source>Only when you tell me (s&amp;kills):</source>
        <translation>Nur wenn Sie es sagen (&amp;Fähigkeiten):</translation>
    </message>
    <message>
        <source>What I do only when you tell me</source>
        <translation>Was ich nur tue, wenn Sie es sagen</translation>
    </message>
    <message>
        <source>D&amp;o it now</source>
        <translation>Jetzt &amp;ausführen</translation>
    </message>
    <message>
        <source>I do the selected skill now, in the house, so you can watch</source>
        <translation>Ich führe die gewählte Fähigkeit jetzt im Haus aus, damit Sie zusehen können</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, dann </translation>
    </message>
    <message>
        <source>First choose, in the list, what I should do.</source>
        <translation>Wählen Sie zuerst in der Liste, was ich tun soll.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation>oder %1</translation>
    </message>
    <message>
        <source>and %1</source>
        <translation>und %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation>noch nicht gelernt</translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation>%1 %: Ja, ich glaube, Sie tun das gerade</translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation>%1 %: Ich glaube nicht, dass Sie das gerade tun</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceChart</name>
    <message>
        <source>How sure I was over the last minutes</source>
        <translation>Wie sicher ich mir in den letzten Minuten war</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation>vor 1 Minute</translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation>vor %1 Minuten</translation>
    </message>
    <message>
        <source>now</source>
        <translation>jetzt</translation>
    </message>
</context>
<context>
    <name>ts::gui::DiaryPanel</name>
    <message>
        <source>At this time (a reminder)</source>
        <translation>Zu dieser Uhrzeit (eine Erinnerung)</translation>
    </message>
    <message>
        <source>After this time</source>
        <translation>Nach dieser Uhrzeit</translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation>Vor dieser Uhrzeit</translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation>Zwischen zwei Uhrzeiten</translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation>Am Morgen</translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation>Am Nachmittag</translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation>Am Abend</translation>
    </message>
    <message>
        <source>At night</source>
        <translation>In der Nacht</translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation>Nur an bestimmten Tagen</translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation>zum Beispiel 17:00</translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation>Geben Sie eine Uhrzeit ein, z. B. 17:00 oder 12:30</translation>
    </message>
    <message>
        <source>and</source>
        <translation>und</translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation>zum Beispiel 18:00</translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation>nicht noch einmal erinnern</translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation>Wenn Sie nicht geantwortet haben, sage ich es nach dieser Zeit noch einmal</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>W&amp;ann:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>U&amp;hrzeit:</translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation>An diesen Tagen
(keiner angehakt: jeden Tag):</translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation>&amp;Erneut erinnern nach:</translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation>Bitte geben Sie die Uhrzeit ein, zum Beispiel 17:00.</translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation>Die Uhrzeit „%1“ gibt es nicht. Bitte geben Sie sie z. B. als 17:00 oder 12:30 ein.</translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation>Die beiden Uhrzeiten sind gleich. Bitte geben Sie eine Anfangszeit und eine spätere Endzeit an.</translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation>Bitte haken Sie die Tage an.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DoingPanel</name>
    <message>
        <source>When I &amp;see you:</source>
        <translation>Wenn ich Sie &amp;sehe bei:</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation>Sie haben mir noch nichts gezeigt, was Sie tun. Zeigen Sie mir unter „Zeigen Sie es mir“ im Hauptfenster zum Beispiel, wie Sie Essen zubereiten; dann erscheint es hier.</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>„%1“</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation>Sie haben mir noch nichts gezeigt, was Sie tun; deshalb kann ich nicht darauf warten.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation>Sagen: %1</translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation>Neue Aufgabe</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation>Bringen Sie mir zuerst mindestens eine Sache bei, die ich tun soll.</translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation>Sagen Sie mir, wann ich es tun soll, oder wählen Sie „Nur wenn Sie es mir sagen“.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation>Eine Erinnerung zu einer Uhrzeit lässt sich noch nicht mit anderen Bedingungen verbinden. Entfernen Sie die anderen Bedingungen, oder bringen Sie sie mir als eigene Aufgabe bei.</translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation>Für eine Erinnerung brauche ich Worte, die ich sagen soll. Gehen Sie zurück und fügen Sie einen Schritt „Etwas sagen“ hinzu.</translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation>Bei einer Erinnerung sage ich die Worte zuletzt. Gehen Sie zurück und schieben Sie den Schritt „Etwas sagen“ ans Ende.</translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation>Bedingungen, die mit „oder“ verbunden sind, brauchen dieselbe Zeitangabe.</translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation>In einer Aufgabe kann nur eine Zeitdauer vorkommen. Geben Sie bei jedem „seit mehr als“ dieselbe Zeit an.</translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation>Nur eine Sache kann „sobald es geschieht“ sein. Die anderen können „solange es so ist“ sein.</translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation>„Sobald es geschieht“ und „seit mehr als“ lassen sich nicht zusammen verwenden.</translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation>Diese Aufgabe wurde in der technischen Ansicht angelegt; dort kann sie auch geändert werden.</translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation>jeden Tag um %1</translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation>%1 um %2</translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation>, und nach %1 noch einmal, wenn ich nicht geantwortet habe</translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation>%1 – sobald es geschieht</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1, seit mehr als %2</translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation>, und solange es anhält, alle %1 wieder</translation>
    </message>
    <message>
        <source>It is so already: “%1” waits until it changes and becomes so again. If you mean “while it is so”, choose that.</source>
        <translation>Es ist schon so: „%1“ wartet, bis es sich ändert und wieder so wird. Wenn Sie „solange es so ist“ meinen, wählen Sie das.</translation>
    </message>
    <message>
        <source>“%1” is always so: it does not change when I do it.</source>
        <translation>„%1“ ist immer so: es ändert nichts daran, wann ich es tue.</translation>
    </message>
    <message>
        <source>You taught me “%1” twice; once is enough.</source>
        <translation>Sie haben mir „%1“ zweimal beigebracht; einmal genügt.</translation>
    </message>
    <message>
        <source>“%1” and “%2” are both moments: they will almost never happen at the same time, so I would hardly ever do it. Make one of them “while it is so” or “at some time within the last”.</source>
        <translation>„%1“ und „%2“ sind beides Augenblicke: sie geschehen fast nie gleichzeitig, also würde ich es kaum je tun. Machen Sie eines davon zu „solange es so ist“ oder „irgendwann in den letzten“.</translation>
    </message>
    <message>
        <source>“%1” lasts only a moment: together with other conditions I would hardly ever find them all so. Choose “the moment it happens” or “at some time within the last”.</source>
        <translation>„%1“ dauert nur einen Augenblick: zusammen mit anderen Bedingungen fände ich kaum je alle erfüllt. Wählen Sie „in dem Augenblick, in dem es geschieht“ oder „irgendwann in den letzten“.</translation>
    </message>
    <message>
        <source>“%1” is either so or not, so this is always true: I would do it all the time.</source>
        <translation>„%1“ ist entweder so oder nicht, also ist das immer wahr: ich würde es die ganze Zeit tun.</translation>
    </message>
    <message>
        <source>“%1” cannot be two things at once, so I would never do it.</source>
        <translation>„%1“ kann nicht zwei Dinge zugleich sein, also würde ich es nie tun.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation>Schritt lernen</translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation>Schritt entfernen</translation>
    </message>
    <message>
        <source>move a step</source>
        <translation>Schritt verschieben</translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation>Bedingung lernen</translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation>Bedingung entfernen</translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation>nur auf Wunsch</translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation>nicht nur auf Wunsch</translation>
    </message>
    <message>
        <source>name it</source>
        <translation>Namen geben</translation>
    </message>
    <message>
        <source>change a step</source>
        <translation>einen Schritt ändern</translation>
    </message>
    <message>
        <source>change a condition</source>
        <translation>eine Bedingung ändern</translation>
    </message>
</context>
<context>
    <name>ts::gui::FetchDetails</name>
    <message>
        <source>Choose one of the things in the house</source>
        <translation>Wählen Sie einen der Gegenstände im Haus</translation>
    </message>
    <message>
        <source>Choose where in the house it should go</source>
        <translation>Wählen Sie, wohin im Haus es soll</translation>
    </message>
    <message>
        <source>What should I &amp;take?</source>
        <translation>Was soll ich &amp;hinbringen?</translation>
    </message>
    <message>
        <source>&amp;Where should I take it?</source>
        <translation>&amp;Wohin soll ich es bringen?</translation>
    </message>
    <message>
        <source>I put it down there, or hand it over there when my arm cannot.</source>
        <translation>Ich stelle es dort ab oder reiche es dort, wenn mein Arm es nicht kann.</translation>
    </message>
    <message>
        <source>To which &amp;table?</source>
        <translation>Zu welchem &amp;Tisch?</translation>
    </message>
    <message>
        <source>I carry it on my tray; what my arm cannot pick up, you put on my tray.</source>
        <translation>Ich trage es auf meinem Tablett; was mein Arm nicht greifen kann, stellen Sie auf mein Tablett.</translation>
    </message>
    <message>
        <source>What should I &amp;bring you?</source>
        <translation>Was soll ich Ihnen &amp;bringen?</translation>
    </message>
    <message>
        <source>I look for it where it is at the time, and bring it to wherever you are.</source>
        <translation>Ich hole es dort, wo es gerade ist, und bringe es dorthin, wo Sie sind.</translation>
    </message>
    <message>
        <source>What should I carr&amp;y?</source>
        <translation>Was soll ich tra&amp;gen?</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation>Mit „%1“ angefangen</translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation>Mit „%1“ aufgehört</translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation>„%1“ unterbrochen, weil etwas Wichtigeres anstand</translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation>„%1“ erledigt</translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation>„%1“ konnte ich nicht zu Ende bringen: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Was ich getan habe</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Warum</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>weil %1</translation>
    </message>
    <message>
        <source>all its steps are done</source>
        <translation>alle Schritte sind erledigt</translation>
    </message>
    <message>
        <source>it had done what it was for</source>
        <translation>es hatte getan, wofür es da war</translation>
    </message>
    <message>
        <source>At %1 on %2: %3.</source>
        <translation>Um %1 am %2: %3.</translation>
    </message>
    <message>
        <source>This is “%1”, which you taught me: %2</source>
        <translation>Das ist „%1“, was Sie mir beigebracht haben: %2</translation>
    </message>
    <message>
        <source>It went wrong: %1. Then %2.</source>
        <translation>Es ist misslungen: %1. Dann %2.</translation>
    </message>
    <message>
        <source>It stopped because %1.</source>
        <translation>Es hörte auf, weil %1.</translation>
    </message>
    <message>
        <source>I did it because %1.</source>
        <translation>Ich tat es, weil %1.</translation>
    </message>
    <message>
        <source>This step is %1.</source>
        <translation>Dieser Schritt ist %1.</translation>
    </message>
    <message>
        <source>you had not answered the reminder yet</source>
        <translation>Sie hatten auf die Erinnerung noch nicht geantwortet</translation>
    </message>
    <message>
        <source>you answered “%1”</source>
        <translation>Sie haben „%1“ geantwortet</translation>
    </message>
    <message>
        <source>Stopped repeating “%1”</source>
        <translation>„%1“ wird nicht mehr wiederholt</translation>
    </message>
    <message>
        <source>Will repeat “%1” as taught</source>
        <translation>Wiederhole „%1“ wie beigebracht</translation>
    </message>
    <message>
        <source>Started “%1” again</source>
        <translation>„%1“ erneut begonnen</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryPanel</name>
    <message>
        <source>started</source>
        <translation>begonnen</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>angehalten</translation>
    </message>
    <message>
        <source>broken off</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>beendet</translation>
    </message>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>went wrong</source>
        <translation>misslungen</translation>
    </message>
    <message>
        <source>Da&amp;y:</source>
        <translation>Ta&amp;g:</translation>
    </message>
    <message>
        <source>◀ &amp;Before</source>
        <translation>◀ &amp;Vorher</translation>
    </message>
    <message>
        <source>Show the day before</source>
        <translation>Den Tag davor zeigen</translation>
    </message>
    <message>
        <source>The day shown</source>
        <translation>Der gezeigte Tag</translation>
    </message>
    <message>
        <source>&amp;After ▶</source>
        <translation>Nachhe&amp;r ▶</translation>
    </message>
    <message>
        <source>Show the day after</source>
        <translation>Den Tag danach zeigen</translation>
    </message>
    <message>
        <source>T&amp;oday</source>
        <translation>H&amp;eute</translation>
    </message>
    <message>
        <source>Show today (in the house&apos;s time)</source>
        <translation>Heute zeigen (in der Zeit des Hauses)</translation>
    </message>
    <message>
        <source>Sho&amp;w only:</source>
        <translation>N&amp;ur zeigen:</translation>
    </message>
    <message>
        <source>Which behaviour to show</source>
        <translation>Welche Aufgabe gezeigt wird</translation>
    </message>
    <message>
        <source>Show the robot&apos;s helper ste&amp;ps</source>
        <translation>Die Hilfss&amp;chritte des Roboters zeigen</translation>
    </message>
    <message>
        <source>Also list the small steps a taught behaviour uses to do things once per occasion</source>
        <translation>Auch die kleinen Schritte zeigen, mit denen eine beigebrachte Aufgabe etwas einmal pro Anlass tut</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Was ich getan habe</translation>
    </message>
    <message>
        <source>The house at that moment</source>
        <translation>Das Haus in diesem Moment</translation>
    </message>
    <message>
        <source>Why, in full</source>
        <translation>Warum, ausführlich</translation>
    </message>
    <message>
        <source>Why d&amp;idn&apos;t it do it?…</source>
        <translation>&amp;Warum ist es nicht geschehen?…</translation>
    </message>
    <message>
        <source>Choose a behaviour and a time: I say which of its conditions were not met then</source>
        <translation>Wählen Sie eine Aufgabe und eine Zeit: Ich sage, welche ihrer Bedingungen damals nicht erfüllt waren</translation>
    </message>
    <message>
        <source>E&amp;xport to CSV…</source>
        <translation>Als CSV e&amp;xportieren…</translation>
    </message>
    <message>
        <source>Save the entries listed here as a file a spreadsheet can open</source>
        <translation>Die hier gezeigten Einträge als Datei für eine Tabellenkalkulation speichern</translation>
    </message>
    <message>
        <source>All behaviours</source>
        <translation>Alle Aufgaben</translation>
    </message>
    <message>
        <source>I did nothing on this day that is listed here.</source>
        <translation>An diesem Tag habe ich nichts getan, was hier aufgeführt ist.</translation>
    </message>
    <message>
        <source>Choose a line to see the house at that moment and why.</source>
        <translation>Wählen Sie eine Zeile, um das Haus in diesem Moment zu sehen und warum.</translation>
    </message>
    <message>
        <source>No picture was taken for this moment.</source>
        <translation>Für diesen Moment wurde kein Bild aufgenommen.</translation>
    </message>
    <message>
        <source>date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Uhrzeit</translation>
    </message>
    <message>
        <source>behaviour</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>what</source>
        <translation>was</translation>
    </message>
    <message>
        <source>why</source>
        <translation>warum</translation>
    </message>
    <message>
        <source>what-the-robot-did-%1.csv</source>
        <translation>was-der-roboter-tat-%1.csv</translation>
    </message>
    <message>
        <source>Export to CSV</source>
        <translation>Als CSV exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-Dateien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Could not export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <source>The list was not saved: %1</source>
        <translation>Die Liste wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saved 1 line to %1.</source>
        <translation>1 Zeile in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Saved %1 lines to %2.</source>
        <translation>%1 Zeilen in %2 gespeichert.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HousePanel</name>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation>Der Gegenstand im Raum: eine Tür, eine Lampe, der Fernseher, ein Sitz …</translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation>&amp;Im Raum:</translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation>Gegenstan&amp;d:</translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation>Zu&amp;stand:</translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation>solange es so ist</translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation>sobald es geschieht (jedes Mal einmal)</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>seit mehr als</translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation>irgendwann in den letzten</translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation>Für Dinge, die nur einen Augenblick dauern, wie die Türklingel</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation>Wenn es dann noch so ist, tue ich es nach dieser Zeit noch einmal. „nie“: nur einmal.</translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation>    und &amp;erneut alle</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Das ganze Haus</translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation>Bitte wählen Sie den Gegenstand im Raum.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation>Das Haus</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Klicken Sie auf die Stelle im Haus.</translation>
    </message>
    <message>
        <source>Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation>Klicken Sie auf das Bild einer Lampe, des Fernsehers oder einer Tür, um sie umzuschalten. Klicken Sie auf den Boden, um dorthin zu gehen, auf einen Sitz, um sich zu setzen. Ziehen Sie sich selbst, um sich zu bewegen. Das Mausrad zoomt.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>ts::gui::Language</name>
    <message>
        <source>There is no translation into “%1”.</source>
        <translation>Es gibt keine Übersetzung für „%1“.</translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation>Die Übersetzung für „%1“ fehlt in diesem Programm.</translation>
    </message>
</context>
<context>
    <name>ts::gui::MainWindow</name>
    <message>
        <source>Teach Me – Show Me: %1</source>
        <translation>Teach Me – Show Me: %1</translation>
    </message>
    <message>
        <source>The robot has not said anything yet.</source>
        <translation>Der Roboter hat noch nichts gesagt.</translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation>Bringen Sie mir etwas &amp;Neues bei</translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation>Dem Roboter beibringen, was er tun soll und wann (Strg+N)</translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation>Was ich ge&amp;lernt habe</translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation>Was ich ge&amp;tan habe</translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation>Das &amp;Haus jetzt</translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation>Der Roboter hat gesagt: „%1“ (um %2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation>&amp;Beibringen</translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation>Bringen Sie mir etwas &amp;Neues bei…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation>&amp;Größere Schrift</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>&amp;Kleinere Schrift</translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation>&amp;Laut sprechen</translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation>Der Roboter spricht seine Worte laut aus und zeigt sie auch in der Sprechblase</translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation>&amp;Technische Einzelheiten (für Fachleute)</translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation>Schriftgröße %1 %</translation>
    </message>
    <message>
        <source>The house now</source>
        <translation>Das Haus jetzt</translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation>Technische Einzelheiten: jedes Verhalten, das ich ausführe</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Klicken Sie auf die Stelle im Haus.</translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation>Das tue ich ab jetzt.</translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation>Bringen Sie mir etwas Neues bei</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation>Bitte schließen Sie zuerst „Bringen Sie mir etwas Neues bei“ ab oder brechen Sie es ab; wählen Sie dann die Sprache.</translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation>&amp;Zeigen Sie es mir</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Einstellungen gespeichert.</translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per occasion” so it acts once until its conditions have stopped holding.</source>
        <translation>Jedes Verhalten, das ich ausführe, so wie die Vorlagen es angelegt haben. Doppelklicken Sie auf eine Priorität, um sie zu ändern (die höhere gewinnt); entfernen Sie den Haken bei „Unterbrechbar“, damit nichts es unterbrechen kann; setzen Sie den Haken bei „Einmal pro Anlass“, damit es nur einmal handelt, bis seine Bedingungen nicht mehr gelten.</translation>
    </message>
    <message>
        <source>&amp;Messages to carers…</source>
        <translation>&amp;Nachrichten an Betreuer…</translation>
    </message>
    <message>
        <source>&amp;Export behaviours…</source>
        <translation>Verhalten e&amp;xportieren…</translation>
    </message>
    <message>
        <source>Save the behaviours in a file, to take them to another home</source>
        <translation>Das Verhalten in einer Datei speichern, um es in ein anderes Zuhause mitzunehmen</translation>
    </message>
    <message>
        <source>&amp;Import behaviours…</source>
        <translation>Verhalten &amp;importieren…</translation>
    </message>
    <message>
        <source>Add the behaviours of a file another home exported</source>
        <translation>Das Verhalten aus einer Datei hinzufügen, die ein anderes Zuhause exportiert hat</translation>
    </message>
    <message>
        <source>Export behaviours</source>
        <translation>Verhalten exportieren</translation>
    </message>
    <message>
        <source>behaviours.json</source>
        <translation>verhalten.json</translation>
    </message>
    <message>
        <source>Behaviours (*.json)</source>
        <translation>Verhalten (*.json)</translation>
    </message>
    <message>
        <source>Import behaviours</source>
        <translation>Verhalten importieren</translation>
    </message>
    <message>
        <source>Teach Me – Show Me: %1 (the real house)</source>
        <translation>Teach Me – Show Me: %1 (das echte Haus)</translation>
    </message>
    <message>
        <source>When the house started</source>
        <translation>Beim Start des Hauses</translation>
    </message>
    <message>
        <source>The house has started. Please note:</source>
        <translation>Das Haus ist gestartet. Bitte beachten:</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (teachshow simulate lists them all).</source>
        <translation>
            <numerusform>… und %n weitere (teachshow simulate listet alle auf).</numerusform>
            <numerusform>… und %n weitere (teachshow simulate listet alle auf).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::MessagesDialog</name>
    <message>
        <source>Messages to carers</source>
        <translation>Nachrichten an Betreuer</translation>
    </message>
    <message>
        <source>Messages to carers, newest first</source>
        <translation>Nachrichten an Betreuer, neueste zuerst</translation>
    </message>
    <message>
        <source>No messages yet. When a behaviour sends a message to a carer, it shows here.</source>
        <translation>Noch keine Nachrichten. Wenn ein Verhalten einem Betreuer eine Nachricht schickt, erscheint sie hier.</translation>
    </message>
    <message>
        <source>Messages to carers: %1, newest first.</source>
        <translation>Nachrichten an Betreuer: %1, neueste zuerst.</translation>
    </message>
</context>
<context>
    <name>ts::gui::OutboxModel</name>
    <message>
        <source>The messages could not be read: %1</source>
        <translation>Die Nachrichten konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Gesendet</translation>
    </message>
    <message>
        <source>Could not be sent</source>
        <translation>Konnte nicht gesendet werden</translation>
    </message>
    <message>
        <source>Waiting: no way to send messages is set up</source>
        <translation>Wartet: Es ist kein Weg zum Senden von Nachrichten eingerichtet</translation>
    </message>
    <message>
        <source>“%1” asked for it</source>
        <translation>„%1“ hat darum gebeten</translation>
    </message>
    <message>
        <source>To %1: %2</source>
        <translation>An %1: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>To</source>
        <translation>An</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Nachricht</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Warum</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlacePanel</name>
    <message>
        <source>you are</source>
        <translation>Sie sind</translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation>ich (der Roboter) bin</translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation>Zeigen Sie es mir im Haus</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Klicken Sie hier und dann auf die Stelle im Bild des Hauses</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>seit mehr als</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>W&amp;ann:</translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation>In oder &amp;bei:</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>im Raum %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>am Platz %1</translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation>Bitte wählen Sie den Ort.</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlanPreview</name>
    <message>
        <source>go into the %1</source>
        <translation>in den Raum %1 fahren</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>zu %1 fahren</translation>
    </message>
    <message>
        <source>come to you</source>
        <translation>zu Ihnen kommen</translation>
    </message>
    <message>
        <source>pick up the %1</source>
        <translation>%1 aufnehmen</translation>
    </message>
    <message>
        <source>put the %1 down there</source>
        <translation>%1 dort abstellen</translation>
    </message>
    <message>
        <source>hand you the %1 on my tray</source>
        <translation>Ihnen %1 auf meinem Tablett reichen</translation>
    </message>
    <message>
        <source>ask you to put the %1 on my tray</source>
        <translation>Sie bitten, %1 auf mein Tablett zu stellen</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 und %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>“%1”: as the house is now I could not, because %2. You can save it all the same: I plan again each time, and the house may have changed by then.</source>
        <translation>„%1“: So wie das Haus jetzt ist, ginge es nicht, weil %2. Sie können es trotzdem speichern: Ich plane jedes Mal neu, und bis dahin kann sich das Haus verändert haben.</translation>
    </message>
    <message>
        <source>“%1”: as the house is now there is nothing to do.</source>
        <translation>„%1“: So wie das Haus jetzt ist, gibt es nichts zu tun.</translation>
    </message>
    <message>
        <source>%1 …</source>
        <translation>%1 …</translation>
    </message>
    <message>
        <source>“%1”: as the house is now I will %2.</source>
        <translation>„%1“: So wie das Haus jetzt ist, werde ich %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::QuestionBar</name>
    <message>
        <source>The robot asks: %1</source>
        <translation>Der Roboter fragt: %1</translation>
    </message>
    <message>
        <source>Answer the robot: “%1” (Alt+%2)</source>
        <translation>Dem Roboter antworten: „%1“ (Alt+%2)</translation>
    </message>
    <message>
        <source>The robot&apos;s screen offers:</source>
        <translation>Der Bildschirm des Roboters bietet an:</translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation>Was ich NICHT tue</translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation>%1: %2 %3, Aufnahme läuft noch</translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation>%1: %2 %3, %4</translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation>Dinge, die Sie getan haben und die zu keiner Tätigkeit gehören: So lerne ich, sie auseinanderzuhalten.</translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation>Eine Aufnahme von „%1“. Wählen Sie sie aus, um sie umzubenennen oder zu löschen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation>Ist das richtig?</translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation>Das haben Sie mir beigebracht. Drücken Sie „Zurück“, um etwas zu ändern, oder „Ab jetzt so machen“, wenn Sie zufrieden sind.</translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation>Der Name, den ich in der Liste der Dinge zeige, die ich gelernt habe</translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>&amp;Technische Einzelheiten zeigen</translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation>Für Fachleute: die Verhalten, Merker und Datenbankabfragen, die ich verwenden werde</translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation>Was Sie mir beigebracht haben:</translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation>Wenn Sie es mir sagen: %1.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, dann </translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation>Eine Fähigkeit (ein Verhalten, das von anderen Verhalten ausgeführt wird), ohne Vorbedingungen.</translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation>Vorlage: %1, Priorität %2, %3</translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation>unterbrechbar</translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation>nicht unterbrechbar</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Auslöser</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Vorbedingung</translation>
    </message>
    <message>
        <source>Also</source>
        <translation>Außerdem</translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation>Jetzt als diese Verhalten gespeichert:</translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation>• %1 (Priorität %2, %3)</translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation>Merker (semantische Sensoren): %1</translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation>Beim Speichern legen die Vorlagen auch die Rücksetz-Verhalten und Merker an; die technische Ansicht im Hauptfenster listet sie auf.</translation>
    </message>
    <message>
        <source>Please give it a name, so you can find it in the list (for example “%1”).</source>
        <translation>Bitte geben Sie ihm einen Namen, damit Sie es in der Liste finden (zum Beispiel „%1“).</translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation>Die Stimme des Roboters ist auf diesem Computer nicht zu hören; seine Worte erscheinen stattdessen in einer Sprechblase im Haus.</translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation>Was ich gelernt habe</translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation>Mit diesen Regeln erkenne ich jede Tätigkeit. Die Zahl in Klammern sagt, wie oft die Regel bei dem, was Sie mir gezeigt haben, richtig lag.</translation>
    </message>
    <message>
        <source>The rules</source>
        <translation>Die Regeln</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>&amp;Technische Einzelheiten zeigen</translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation>Jeder Regelsatz des geboosteten C4.5-Modells und woraus er gelernt hat</translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation>    Gelernt aus %1 Augenblicken davon und %2 anderen Augenblicken; geboostete C4.5-Regeln, %3 Durchgänge:</translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation>    Durchgang %1</translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation>Ich habe noch nichts gelernt. Zeigen Sie mir eine Tätigkeit und drücken Sie dann „Lernen“.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation>Jemand ist an der Tür</translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation>nirgends</translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation>%1: %2 seit %3</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Jetzt</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Seit</translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>Test of “%1”</source>
        <translation>Probe von „%1“</translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation>Sie haben mich gebeten, es auszuprobieren</translation>
    </message>
    <message>
        <source>The real house gave no sensors.</source>
        <translation>Das echte Haus hat keine Sensoren geliefert.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot go faster.</source>
        <translation>Das ist das echte Haus: Seine Zeit ist die echte Zeit, sie kann nicht schneller laufen.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot be paused.</source>
        <translation>Das ist das echte Haus: Seine Zeit ist die echte Zeit, sie kann nicht angehalten werden.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, I cannot jump ahead.</source>
        <translation>Das ist das echte Haus: Seine Zeit ist die echte Zeit, ich kann nicht vorspringen.</translation>
    </message>
    <message>
        <source>I do not know anything called “%1” any more.</source>
        <translation>Ich kenne nichts mehr, das „%1“ heißt.</translation>
    </message>
    <message>
        <source>“%1”, as you asked</source>
        <translation>„%1“, wie Sie es wollten</translation>
    </message>
    <message>
        <source>you asked me to do it now</source>
        <translation>Sie haben mich gebeten, es jetzt zu tun</translation>
    </message>
    <message>
        <source>Something could not be saved: %1</source>
        <translation>Etwas konnte nicht gespeichert werden: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::SettingsDialog</name>
    <message>
        <source>forever</source>
        <translation>für immer</translation>
    </message>
    <message>
        <source>1 year</source>
        <translation>1 Jahr</translation>
    </message>
    <message numerus="yes">
        <source>%n days</source>
        <translation>
            <numerusform>%n Tag</numerusform>
            <numerusform>%n Tage</numerusform>
        </translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Older changes of the sensors are thinned out to save room</source>
        <translation>Ältere Änderungen der Sensoren werden ausgedünnt, um Platz zu sparen</translation>
    </message>
    <message>
        <source>&amp;Keep the detailed sensor log for:</source>
        <translation>Genaues Sensorprotokoll &amp;aufbewahren für:</translation>
    </message>
    <message>
        <source>What you taught me, what you showed me and what I learnt are always kept.</source>
        <translation>Was Sie mir beigebracht und gezeigt haben und was ich gelernt habe, bleibt immer erhalten.</translation>
    </message>
    <message>
        <source>The choice could not be saved: %1</source>
        <translation>Die Auswahl konnte nicht gespeichert werden: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation>Ich lerne schon.</translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation>Bitte drücken Sie zuerst „Ich bin fertig“; dann kann ich lernen, was Sie mir gezeigt haben.</translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation>Es gibt noch nichts zu lernen: Bitte zeigen Sie mir zuerst eine Tätigkeit.</translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation>Das Lernen wurde abgebrochen. Was ich vorher wusste, bleibt erhalten.</translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation>Ich habe gelernt: %1. Drücken Sie „Testen Sie mich“ und tun Sie es noch einmal; dann sehen Sie, ob ich es erkenne.</translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation>Diese Tätigkeit wird gerade aufgenommen; bitte beenden Sie sie zuerst.</translation>
    </message>
    <message>
        <source>I stopped before checking how well I recognise it.</source>
        <translation>Ich habe aufgehört, bevor ich prüfen konnte, wie gut ich es erkenne.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation>1 Augenblick</translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation>%1 Augenblicke</translation>
    </message>
    <message>
        <source>Show me</source>
        <translation>Zeigen Sie es mir</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation>Wie soll diese Tätigkeit heißen?</translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation>Ich lerne „%1“… %p %</translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation>Zeigen Sie mir, was Sie tun</translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation>Schreiben Sie, was Sie tun, drücken Sie den grünen Knopf und tun Sie es im Haus (schalten Sie Dinge ein und aus, bewegen Sie die Person). Drücken Sie den roten Knopf, wenn Sie fertig sind.</translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation>&amp;Was tun Sie gerade?</translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation>zum Beispiel: Essen zubereiten</translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation>Ein paar Worte für das, was Sie tun, z. B. „Essen zubereiten“ oder „Fernsehen“</translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation>Zeigen be&amp;ginnen</translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation>Ich bin &amp;fertig</translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation>Drücken Sie hier, wenn Sie mit dem Zeigen fertig sind</translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation>Was Sie mir zeigen</translation>
    </message>
    <message>
        <source>For</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation>Was Sie mir gerade zeigen</translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation>Aufnehmen, was ich NI&amp;CHT tue</translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation>Tun Sie andere Dinge im Haus (keine Ihrer Tätigkeiten), damit ich sie auseinanderhalten kann</translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation>Was Sie mir gezeigt haben</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Aufnahmen</translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation>Zeigen Sie mir &amp;mehr davon</translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation>Die gewählte Tätigkeit noch einmal aufnehmen, damit ich sie besser lerne</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>&amp;Umbenennen…</translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation>Der gewählten Tätigkeit einen anderen Namen geben</translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation>L&amp;öschen…</translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation>Die gewählte Aufnahme löschen</translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation>L&amp;ernen</translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation>Jede Tätigkeit lernen, die Sie mir gezeigt haben</translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation>&amp;Regeln lesen</translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation>In Worten sehen, wie ich jede Tätigkeit erkenne</translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation>Testen Sie m&amp;ich</translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation>Eine Tätigkeit noch einmal tun und sehen, ob ich sie erkenne</translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation>Lernen abbre&amp;chen</translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation>Bitte schreiben Sie zuerst, was Sie innerhalb von „%1“ tun, zum Beispiel „Heißes Getränk zubereiten“.</translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation>Bitte schreiben Sie zuerst, was Sie tun, zum Beispiel „Essen zubereiten“.</translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Dieser Name ist zu lang (%1 Zeichen). Bitte nehmen Sie ein paar Worte, höchstens %2 Zeichen.</translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation>Sie zeigen mir schon drei ineinanderliegende Tätigkeiten; tiefer geht es bei mir nicht. Drücken Sie zuerst „Ich bin fertig“.</translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation>Sie haben mir „%1“ schon gezeigt. Um mir mehr davon zu zeigen, wählen Sie unten eine seiner Aufnahmen und drücken Sie „Zeigen Sie mir mehr davon“; oder schreiben Sie einen anderen Namen.</translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation>Sie nehmen gerade auf, was Sie NICHT tun; drücken Sie zuerst „Ich bin fertig“.</translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation>Tun Sie es jetzt im Haus. Drücken Sie den roten Knopf, wenn Sie fertig sind.</translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation>was Sie nicht tun</translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation>„%1“ ist beendet. Machen Sie weiter oder drücken Sie noch einmal den roten Knopf.</translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation>Danke: Ich habe %1 von „%2“ gespeichert.</translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation>Tun Sie jetzt andere Dinge im Haus, keine Ihrer Tätigkeiten. Drücken Sie den roten Knopf, wenn Sie fertig sind.</translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation>Bitte schreiben Sie einen Namen, zum Beispiel „Essen zubereiten“.</translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation>„%1“ heißt jetzt „%2“.</translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation>was Sie NICHT tun</translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation>Diese Aufnahme von „%1“ löschen? Das lässt sich nicht rückgängig machen.</translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation>Die Aufnahme ist gelöscht. Drücken Sie „Lernen“, damit ich aus dem Rest neu lerne.</translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation>Tun Sie dabei noch etwas? Schreiben Sie, &amp;was:</translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation>Dar&amp;in beginnen</translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation>Eine kleinere Tätigkeit innerhalb von „%1“ beginnen (bis zu drei Ebenen)</translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation>Aufnehmen, was Sie im Haus tun</translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation>zum Beispiel: Heißes Getränk zubereiten</translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation>Drücken Sie hier, wenn „%1“ fertig ist</translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation>was ich NICHT tue</translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation>Ich beobachte, was Sie tun und was KEINE Ihrer Tätigkeiten ist.</translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation>Ich beobachte: „%1“.</translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation>Ich beobachte: „%1“, innerhalb von „%2“.</translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation>Was ich NICHT tue</translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation>Bisher gespeichert: %1.</translation>
    </message>
    <message>
        <source>Checking what I learnt on what you showed me… %p %</source>
        <translation>Ich prüfe das Gelernte an dem, was Sie mir gezeigt haben… %p %</translation>
    </message>
    <message>
        <source>How well I recognise what you showed me (I checked each demonstration with what I learnt from the others):</source>
        <translation>Wie gut ich erkenne, was Sie mir gezeigt haben (ich habe jede Vorführung mit dem geprüft, was ich aus den anderen gelernt habe):</translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation>An einen Ort fahren</translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation>Zu Ihnen kommen</translation>
    </message>
    <message>
        <source>Say something</source>
        <translation>Etwas sagen</translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation>Mein Tablett heben oder senken</translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation>Eine Weile warten</translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation>Was ich gelernt habe: „%1“</translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation>Ich fahre an einen Ort im Haus, den Sie wählen.</translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation>Ich komme dorthin, wo Sie gerade sind.</translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation>Ich sage die Worte, die Sie schreiben, laut und in einer Sprechblase.</translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation>Ich hebe mein Tablett (um etwas zu tragen) oder senke es.</translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation>Ich warte eine Weile vor dem nächsten Schritt.</translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation>Etwas, das ich früher gelernt habe, hier als ein Schritt.</translation>
    </message>
    <message>
        <source>Bring me something</source>
        <translation>Mir etwas bringen</translation>
    </message>
    <message>
        <source>Take something to a place</source>
        <translation>Etwas an einen Ort bringen</translation>
    </message>
    <message>
        <source>Carry something to the table</source>
        <translation>Etwas zum Tisch tragen</translation>
    </message>
    <message>
        <source>I fetch a thing you choose and hand it to you, wherever it is then.</source>
        <translation>Ich hole einen Gegenstand, den Sie wählen, und reiche ihn Ihnen, wo immer er dann ist.</translation>
    </message>
    <message>
        <source>I take a thing you choose to a place you choose and put it down there.</source>
        <translation>Ich bringe einen Gegenstand, den Sie wählen, an einen Ort, den Sie wählen, und stelle ihn dort ab.</translation>
    </message>
    <message>
        <source>I carry a thing you choose, such as the meal, to a table on my tray.</source>
        <translation>Ich trage einen Gegenstand, den Sie wählen, etwa das Essen, auf meinem Tablett zu einem Tisch.</translation>
    </message>
</context>
<context>
    <name>ts::gui::StepListModel</name>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
</context>
<context>
    <name>ts::gui::TeachWizard</name>
    <message>
        <source>Teach me something new</source>
        <translation>Bringen Sie mir etwas Neues bei</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Weiter</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Zurück</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation>Ab &amp;jetzt so machen</translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation>Weiter zur nächsten Frage</translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation>Zurückgehen und ändern, was Sie gesagt haben</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation>„%1“ ändern</translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation>%1 (Fähigkeit)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Verhalten</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Priorität</translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation>Unterbrechbar</translation>
    </message>
    <message>
        <source>On</source>
        <translation>An</translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation>Vorbedingungen (SQL)</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Aktionen</translation>
    </message>
    <message>
        <source>Ticked: after it has run, it waits until its conditions have stopped holding before it runs again. The same message to a carer is sent at most once in 10 minutes in any case.</source>
        <translation>Angehakt: Nach einem Durchlauf wartet es, bis seine Bedingungen nicht mehr gelten, bevor es erneut läuft. Dieselbe Nachricht an eine Betreuungsperson wird ohnehin höchstens einmal in 10 Minuten gesendet.</translation>
    </message>
    <message>
        <source>Once per occasion</source>
        <translation>Einmal pro Anlass</translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation>Testen Sie mich</translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation>Tun Sie die Tätigkeit noch einmal im Haus. Ein Balken wird grün, wenn ich glaube, dass Sie sie gerade tun (zu mehr als 50 % sicher).</translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation>Ich habe noch keine Tätigkeit gelernt. Zeigen Sie mir zuerst eine und drücken Sie dann „Lernen“.</translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation>Wie sicher ich mir in den letzten %1 Minuten war:</translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation>&amp;Zurück zum Zeigen</translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation>Den Test beenden und zum Aufnehmen und Lernen zurückkehren</translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation>%1 (Teil von „%2“)</translation>
    </message>
    <message>
        <source>Why?</source>
        <translation>Warum?</translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation>Die Regeln hinter meiner Antwort zu „%1“ zeigen</translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation>Ich bin mir bei „%2“ zu %1 % sicher, weil:</translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation>keine Regel passt zu dem, was gerade geschieht.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsModel</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Press Space to switch it</source>
        <translation>Drücken Sie die Leertaste, um es umzuschalten</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsPanel</name>
    <message>
        <source>&amp;Things in this room:</source>
        <translation>&amp;Dinge in diesem Raum:</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Things in this room</source>
        <translation>Dinge in diesem Raum</translation>
    </message>
    <message>
        <source>Tick a thing to switch it on or open it; Space switches the one selected.</source>
        <translation>Haken Sie etwas an, um es einzuschalten oder zu öffnen; die Leertaste schaltet das gewählte um.</translation>
    </message>
    <message>
        <source>Show &amp;names on the house</source>
        <translation>&amp;Namen im Haus zeigen</translation>
    </message>
    <message>
        <source>Write every thing&apos;s name under its picture</source>
        <translation>Den Namen jedes Dings unter sein Bild schreiben</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Das ganze Haus</translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation>Die Zeit im Haus</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausieren</translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation>Die Uhr im Haus anhalten (zum Weiterlaufen noch einmal drücken)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Echtzeit</translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation>Die Zeit im Haus läuft %1-mal schneller</translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation>z. B. 11:59</translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation>Geben Sie eine Uhrzeit ein und drücken Sie „Vorstellen“, um die Uhr darauf vorzustellen</translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation>&amp;Vorstellen</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation>  (angehalten)</translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation>„%1“ ist keine Uhrzeit. Schreiben Sie sie z. B. als 11:59 oder 17:00.</translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation>Die Uhr wurde auf %1 vorgestellt.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time</source>
        <translation>Das ist das echte Haus: Seine Zeit ist die echte Zeit</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation>Was soll ich tun?</translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation>Das sind die Dinge, die ich schon kann. Wählen Sie eines aus, füllen Sie die Einzelheiten aus und drücken Sie „Merken“. Sie können mir mehrere Schritte nacheinander beibringen.</translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation>Was ich kann</translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation>Wohin soll ich fahren?</translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation>Wählen Sie einen Ort im Haus aus der Liste</translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation>Zeigen Sie es mir im &amp;Haus</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Klicken Sie hier und dann auf die Stelle im Bild des Hauses</translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation>Ich komme dorthin, wo Sie gerade sind.</translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation>Was soll ich &amp;sagen?</translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation>Zum Beispiel: Es ist Zeit für Ihre Medikamente</translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation>Schreiben Sie die Worte, die ich sagen soll, und drücken Sie dann die Eingabetaste oder „Merken“</translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation>Mein Tablett heben (um etwas zu tragen)</translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation>Mein Tablett senken</translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation>Wartezeit:</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Merken</translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation>Diesen Schritt in mein Gedächtnis aufnehmen</translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation>Ihre Schritte, der Reihe nach</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Nach &amp;oben</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Nach &amp;unten</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>Ent&amp;fernen</translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation>Den gewählten Schritt vergessen</translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation>Ich &amp;kann:</translation>
    </message>
    <message>
        <source>Details:</source>
        <translation>Einzelheiten:</translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation>Ihre Schritte, in der &amp;Reihenfolge, in der ich sie tue:</translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation>Ich tue alles, was Sie mir als „%1“ beigebracht haben.</translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation>Dorthin kann ich nicht fahren. Bitte wählen Sie einen der Orte in der Liste.</translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation>Ich komme von hier aus nicht zu „%1“: Der Weg ist versperrt. Bitte wählen Sie einen anderen Ort.</translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation>Wählen Sie zuerst links eines der Dinge, die ich kann.</translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation>Bitte wählen Sie, wohin ich fahren soll.</translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation>Bitte schreiben Sie die Worte, die ich sagen soll.</translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation>Dorthin kann ich nicht fahren. Bitte klicken Sie näher an einen Ort (einen Stuhl, das Sofa, eine Türöffnung) oder wählen Sie einen aus der Liste.</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation>Bringen Sie mir mindestens eine Sache bei: Wählen Sie sie aus, füllen Sie die Einzelheiten aus und drücken Sie dann „Merken“.</translation>
    </message>
    <message>
        <source>Those words are too long for me to say (%1 letters). Please use at most %2 letters.</source>
        <translation>Diese Worte sind mir zu lang (%1 Zeichen). Bitte verwenden Sie höchstens %2 Zeichen.</translation>
    </message>
    <message>
        <source>The words have a character I cannot say (such as a control character). Please type them again.</source>
        <translation>Die Worte enthalten ein Zeichen, das ich nicht sagen kann (etwa ein Steuerzeichen). Bitte geben Sie sie noch einmal ein.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>Än&amp;dern</translation>
    </message>
    <message>
        <source>Put the details above in the place of the step that is selected</source>
        <translation>Die Angaben oben an die Stelle des gewählten Schritts setzen</translation>
    </message>
    <message>
        <source>First choose the step to change in the list below.</source>
        <translation>Wählen Sie zuerst in der Liste unten den Schritt, den Sie ändern wollen.</translation>
    </message>
    <message>
        <source>Please choose which thing I should fetch or carry.</source>
        <translation>Bitte wählen Sie, welchen Gegenstand ich holen oder tragen soll.</translation>
    </message>
    <message>
        <source>Please choose where I should take it.</source>
        <translation>Bitte wählen Sie, wohin ich es bringen soll.</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation>Sekunden</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>Minuten</translation>
    </message>
    <message>
        <source>hours</source>
        <translation>Stunden</translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation>Wann soll ich es tun?</translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation>Wählen Sie, was mich dazu bringen soll, füllen Sie die Einzelheiten aus und drücken Sie „Merken“. Wenn Sie mir mehrere Dinge beibringen, warte ich, bis alle zutreffen.</translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation>Wenn im Haus etwas &amp;geschieht</translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation>Eine Tür geht auf, der Fernseher ist an, es klingelt …</translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation>Wenn Sie gerade etwas &amp;tun</translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation>Etwas, das Sie mir unter „Zeigen Sie es mir“ gezeigt haben, z. B. Essen zubereiten</translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation>Wenn Sie oder ich an einem &amp;Ort sind</translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation>Wo Sie sind oder wo ich bin</translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation>Zu einer &amp;Uhrzeit oder an einem Tag</translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation>Wie ein Kalender: eine Uhrzeit, bestimmte Tage oder eine Tageszeit</translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation>&amp;Nur wenn Sie es mir sagen</translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation>Ich lerne es als neue Fähigkeit und tue es, wenn Sie mich darum bitten, oder als Teil von etwas anderem, das Sie mir beibringen</translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation>Ich tue es nicht von selbst. Ich behalte es in meiner Liste der Dinge, die ich kann. So können Sie es in anderem verwenden, das Sie mir beibringen, und mich im Hauptfenster mit „Jetzt ausprobieren“ darum bitten.</translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation>Setzen Sie hier einen Haken, wenn entweder diese oder die Bedingung darüber genügen soll</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Merken</translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation>Diese Bedingung in mein Gedächtnis aufnehmen</translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation>Wann ich es tue</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Ent&amp;fernen</translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation>Die gewählte Bedingung vergessen</translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation>Wann i&amp;ch es tue:</translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation>Wie lange? Bitte geben Sie eine Zeit an, die länger als null ist.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation>Eine Erinnerung zu einer Uhrzeit lässt sich noch nicht mit anderen Bedingungen verbinden. Entfernen Sie zuerst die anderen, oder bringen Sie mir die Erinnerung getrennt bei.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation>Eine Erinnerung zu einer Uhrzeit lässt sich noch nicht mit anderen Bedingungen verbinden.</translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation>Diesen Ort kenne ich nicht. Bitte klicken Sie näher an einen Ort oder wählen Sie einen aus der Liste.</translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation>Sagen Sie mir, wann ich es tun soll: Wählen Sie aus, füllen Sie die Einzelheiten aus und drücken Sie „Merken“. Oder wählen Sie „Nur wenn Sie es mir sagen“.</translation>
    </message>
    <message>
        <source>First choose the condition to change in the list below.</source>
        <translation>Wählen Sie zuerst in der Liste unten die Bedingung, die Sie ändern wollen.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>Än&amp;dern</translation>
    </message>
    <message>
        <source>Put the details above in the place of the condition that is selected</source>
        <translation>Die Angaben oben an die Stelle der gewählten Bedingung setzen</translation>
    </message>
    <message>
        <source>O&amp;r: another way it can be</source>
        <translation>Ode&amp;r: So kann es auch sein</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhyDialog</name>
    <message>
        <source>Why didn&apos;t it do it?</source>
        <translation>Warum ist es nicht geschehen?</translation>
    </message>
    <message>
        <source>&amp;Behaviour:</source>
        <translation>&amp;Aufgabe:</translation>
    </message>
    <message>
        <source>&amp;At:</source>
        <translation>&amp;Um:</translation>
    </message>
    <message>
        <source>What it waits for, as it was then:</source>
        <translation>Worauf es wartet, wie es damals war:</translation>
    </message>
    <message>
        <source>Its conditions, met or not</source>
        <translation>Seine Bedingungen, erfüllt oder nicht</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>I have not been taught anything yet, so there is nothing to explain.</source>
        <translation>Mir wurde noch nichts beigebracht, also gibt es nichts zu erklären.</translation>
    </message>
    <message>
        <source>✓ yes: %1</source>
        <translation>✓ ja: %1</translation>
    </message>
    <message>
        <source>✗ no: %1</source>
        <translation>✗ nein: %1</translation>
    </message>
    <message>
        <source>met: %1</source>
        <translation>erfüllt: %1</translation>
    </message>
    <message>
        <source>not met: %1</source>
        <translation>nicht erfüllt: %1</translation>
    </message>
    <message>
        <source>It waits for nothing: it may run at any time.</source>
        <translation>Es wartet auf nichts: Es kann jederzeit laufen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::style</name>
    <message>
        <source> minute</source>
        <translation> Minute</translation>
    </message>
    <message>
        <source> minutes</source>
        <translation> Minuten</translation>
    </message>
</context>
</TS>
