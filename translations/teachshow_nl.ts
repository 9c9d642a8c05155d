<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="nl_NL">
<context>
    <name>QLineEdit</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Ongedaan maken</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Opnieu&amp;w</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>K&amp;nippen</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>&amp;Kopiëren</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>&amp;Plakken</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Verwijderen</translation>
    </message>
    <message>
        <source>Select All</source>
        <translation>Alles selecteren</translation>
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
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Sluiten</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Ja</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Nee</translation>
    </message>
</context>
<context>
    <name>QTabBar</name>
    <message>
        <source>Scroll Left</source>
        <translation>Naar links schuiven</translation>
    </message>
    <message>
        <source>Scroll Right</source>
        <translation>Naar rechts schuiven</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>Commit</source>
        <translation>Doorvoeren</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Hulp</translation>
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
        <translation>Het programma kon niet starten:

%1</translation>
    </message>
    <message>
        <source>This database is in use by another program: %1 (process %2) on %3, since %4.</source>
        <translation>Deze database wordt gebruikt door een ander programma: %1 (proces %2) op %3, sinds %4.</translation>
    </message>
    <message>
        <source>You can look at it read-only: nothing is saved and the house does not run.</source>
        <translation>U kunt hem alleen-lezen bekijken: er wordt niets opgeslagen en het huis draait niet.</translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation>&amp;Alleen-lezen openen</translation>
    </message>
    <message>
        <source>This database belongs to the house &quot;%1&quot;; replace it with &quot;%2&quot;?</source>
        <translation>Deze database hoort bij het huis ‘%1’; vervangen door ‘%2’?</translation>
    </message>
    <message>
        <source>A backup copy of the database is written first. Sensors the new house lacks keep their history but are no longer shown.</source>
        <translation>Eerst wordt een reservekopie van de database geschreven. Sensoren die het nieuwe huis niet heeft, houden hun geschiedenis maar worden niet meer getoond.</translation>
    </message>
    <message>
        <source>&amp;Replace the house</source>
        <translation>Het huis &amp;vervangen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Afsluiten</translation>
    </message>
    <message>
        <source>This database is in use by another program.</source>
        <translation>Deze database wordt door een ander programma gebruikt.</translation>
    </message>
</context>
<context>
    <name>ts::Actions</name>
    <message>
        <source>send %1 to %2</source>
        <translation>%1 naar %2 sturen</translation>
    </message>
    <message>
        <source>there is no outbox to send messages from</source>
        <translation>er is geen postvak om berichten uit te versturen</translation>
    </message>
    <message>
        <source>go into the %1</source>
        <translation>de ruimte %1 in rijden</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>naar %1 rijden</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1</source>
        <translation>de robot kan niet naar %1</translation>
    </message>
    <message>
        <source>go to where I am</source>
        <translation>naar mij toe komen</translation>
    </message>
    <message>
        <source>raise the tray</source>
        <translation>het dienblad omhoog doen</translation>
    </message>
    <message>
        <source>lower the tray</source>
        <translation>het dienblad omlaag doen</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>%1 zeggen</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>count one more in %1</source>
        <translation>bij %1 er een bij tellen</translation>
    </message>
    <message>
        <source>remember that %1 is %2</source>
        <translation>onthouden dat %1 %2 is</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>%1 op %2 zetten</translation>
    </message>
    <message>
        <source>there is no sensor %1 any more</source>
        <translation>sensor %1 bestaat niet meer</translation>
    </message>
    <message>
        <source>wait %1</source>
        <translation>%1 wachten</translation>
    </message>
    <message>
        <source>not sent again: the same message went to %1 at %2</source>
        <translation>niet opnieuw verstuurd: hetzelfde bericht ging om %2 naar %1</translation>
    </message>
    <message>
        <source>white</source>
        <translation>wit</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>geel</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rood</translation>
    </message>
    <message>
        <source>green</source>
        <translation>groen</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>blauw</translation>
    </message>
    <message>
        <source>turn the light off</source>
        <translation>het licht uitdoen</translation>
    </message>
    <message>
        <source>turn the light %1</source>
        <translation>het licht %1 maken</translation>
    </message>
    <message>
        <source>nod</source>
        <translation>knikken</translation>
    </message>
    <message>
        <source>look down</source>
        <translation>naar beneden kijken</translation>
    </message>
    <message>
        <source>lean back</source>
        <translation>achterover leunen</translation>
    </message>
    <message>
        <source>shake the torso</source>
        <translation>de romp schudden</translation>
    </message>
    <message>
        <source>stand up straight</source>
        <translation>rechtop gaan staan</translation>
    </message>
    <message>
        <source>ask %1 on the screen (%2)</source>
        <translation>%1 op het scherm vragen (%2)</translation>
    </message>
    <message>
        <source>the last step did not work (%1)</source>
        <translation>de laatste stap lukte niet (%1)</translation>
    </message>
    <message>
        <source>the house changed</source>
        <translation>het huis is veranderd</translation>
    </message>
    <message>
        <source>the house kept changing while I tried</source>
        <translation>het huis bleef veranderen terwijl ik het probeerde</translation>
    </message>
    <message>
        <source>nothing to do</source>
        <translation>niets te doen</translation>
    </message>
    <message>
        <source>plan again to %1 (%2): %3</source>
        <translation>opnieuw plannen om %1 (%2): %3</translation>
    </message>
    <message>
        <source>plan to %1: %2</source>
        <translation>plan om %1: %2</translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>omdat %1</translation>
    </message>
    <message>
        <source>bring me the %1</source>
        <translation>%1 naar mij brengen</translation>
    </message>
    <message>
        <source>take the %1 to the %2</source>
        <translation>%1 naar de %2 brengen</translation>
    </message>
    <message>
        <source>carry the %1 to the %2</source>
        <translation>%1 naar de %2 dragen</translation>
    </message>
    <message>
        <source>clear the %1 (things go to the %2)</source>
        <translation>de %1 afruimen (de dingen gaan naar de %2)</translation>
    </message>
    <message>
        <source>the plans for fetching and carrying could not be read: %1</source>
        <translation>de plannen voor halen en brengen konden niet worden gelezen: %1</translation>
    </message>
    <message>
        <source>this house has no such object</source>
        <translation>dit huis heeft zo&apos;n voorwerp niet</translation>
    </message>
    <message>
        <source>basic</source>
        <translation>neutraal</translation>
    </message>
    <message>
        <source>happy</source>
        <translation>blij</translation>
    </message>
    <message>
        <source>sad</source>
        <translation>verdrietig</translation>
    </message>
    <message>
        <source>surprised</source>
        <translation>verrast</translation>
    </message>
    <message>
        <source>show a %1 face</source>
        <translation>een %1 gezicht tonen</translation>
    </message>
    <message>
        <source>offer %1 on the screen</source>
        <translation>%1 op het scherm aanbieden</translation>
    </message>
    <message>
        <source>take %1 off the screen</source>
        <translation>%1 van het scherm halen</translation>
    </message>
    <message>
        <source>I do not know how to %1</source>
        <translation>ik weet niet hoe ik %1</translation>
    </message>
    <message>
        <source>I could not work out how to %1: the plan would be too long</source>
        <translation>ik kon niet bedenken hoe ik %1: het plan zou te lang worden</translation>
    </message>
    <message>
        <source>there is no way I can %1 now</source>
        <translation>ik kan nu op geen enkele manier %1</translation>
    </message>
    <message>
        <source>pick up the %1 onto the tray</source>
        <translation>%1 oppakken en op het dienblad zetten</translation>
    </message>
    <message>
        <source>put the %1 down here</source>
        <translation>%1 hier neerzetten</translation>
    </message>
    <message>
        <source>offer the %1 on the tray</source>
        <translation>%1 op het dienblad aanbieden</translation>
    </message>
    <message>
        <source>ask for the %1 to be put on the tray</source>
        <translation>vragen om %1 op het dienblad te zetten</translation>
    </message>
    <message>
        <source>my tray</source>
        <translation>mijn dienblad</translation>
    </message>
    <message>
        <source>you</source>
        <translation>u</translation>
    </message>
    <message>
        <source>I cannot fetch or carry anything: %1</source>
        <translation>Ik kan niets halen of dragen: %1</translation>
    </message>
    <message>
        <source>A planning file was left out: %1</source>
        <translation>Een planningsbestand is weggelaten: %1</translation>
    </message>
</context>
<context>
    <name>ts::Behaviours</name>
    <message>
        <source>there is no room for another taught sensor (ids %1 to %2 are all used)</source>
        <translation>er is geen ruimte meer voor nog een aangeleerde sensor (de nummers %1 tot %2 zijn allemaal in gebruik)</translation>
    </message>
    <message>
        <source>the behaviour needs a name</source>
        <translation>de taak heeft een naam nodig</translation>
    </message>
    <message>
        <source>there is no step for the robot to do</source>
        <translation>er is geen stap die de robot moet doen</translation>
    </message>
    <message>
        <source>the priority must be between 0 and 1000</source>
        <translation>de prioriteit moet tussen 0 en 1000 liggen</translation>
    </message>
    <message>
        <source>there are no words to say</source>
        <translation>er zijn geen woorden om te zeggen</translation>
    </message>
    <message>
        <source>the place %1 is not in this house</source>
        <translation>de plek %1 is niet in dit huis</translation>
    </message>
    <message>
        <source>there is no skill called %1</source>
        <translation>er is geen vaardigheid met de naam %1</translation>
    </message>
    <message>
        <source>there is no behaviour %1</source>
        <translation>er is geen taak %1</translation>
    </message>
    <message>
        <source>there is already a behaviour called %1</source>
        <translation>er is al een taak met de naam %1</translation>
    </message>
    <message>
        <source>the behaviour could not be renamed to %1: %2</source>
        <translation>de naam van de taak kon niet in %1 worden veranderd: %2</translation>
    </message>
    <message>
        <source>the behaviour %1 cannot be used: %2</source>
        <translation>de taak %1 kan niet worden gebruikt: %2</translation>
    </message>
    <message>
        <source>a behaviour needs a name</source>
        <translation>een taak heeft een naam nodig</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be saved: %2</source>
        <translation>de taak %1 kon niet worden opgeslagen: %2</translation>
    </message>
    <message>
        <source>the action</source>
        <translation>de actie uitvoeren</translation>
    </message>
    <message>
        <source>could not %1</source>
        <translation>kon niet %1</translation>
    </message>
    <message>
        <source>could not %1: %2</source>
        <translation>kon niet %1: %2</translation>
    </message>
    <message>
        <source>part of %1</source>
        <translation>deel van %1</translation>
    </message>
    <message>
        <source>skills run each other too deeply (at %1)</source>
        <translation>vaardigheden starten elkaar te diep genest (bij %1)</translation>
    </message>
    <message>
        <source>skip %1</source>
        <translation>%1 overslaan</translation>
    </message>
    <message>
        <source>%1 does not hold</source>
        <translation>niet voldaan: %1</translation>
    </message>
    <message>
        <source>the message to %1 could not be kept: %2</source>
        <translation>het bericht aan %1 kon niet worden bewaard: %2</translation>
    </message>
    <message>
        <source>it was changed, disabled or deleted</source>
        <translation>de taak is gewijzigd, uitgezet of verwijderd</translation>
    </message>
    <message>
        <source>%1 no longer holds</source>
        <translation>niet meer voldaan: %1</translation>
    </message>
    <message>
        <source>%1 (priority %2) has a higher priority</source>
        <translation>%1 (prioriteit %2) gaat voor</translation>
    </message>
    <message>
        <source>all its actions are done</source>
        <translation>alle acties zijn gedaan</translation>
    </message>
    <message>
        <source>it will try again after %1, at %2 at the earliest</source>
        <translation>nieuwe poging na %1, op zijn vroegst om %2</translation>
    </message>
    <message>
        <source>the skill needs a name</source>
        <translation>de vaardigheid heeft een naam nodig</translation>
    </message>
    <message>
        <source>there is no step in the skill %1</source>
        <translation>de vaardigheid %1 heeft geen stap</translation>
    </message>
    <message>
        <source> runs </source>
        <translation> start </translation>
    </message>
    <message>
        <source>, which runs </source>
        <translation>, en die start </translation>
    </message>
    <message>
        <source>the skill would run itself for ever: %1</source>
        <translation>de vaardigheid zou zichzelf eindeloos starten: %1</translation>
    </message>
    <message>
        <source>the skill %1 is used by %2</source>
        <translation>de vaardigheid %1 wordt gebruikt door %2</translation>
    </message>
    <message>
        <source>Lowers the tray when nothing is on it.</source>
        <translation>Doet het dienblad omlaag als er niets op staat.</translation>
    </message>
    <message>
        <source>Goes to the person and lowers the tray if it is empty.</source>
        <translation>Gaat naar de persoon en doet het dienblad omlaag als het leeg is.</translation>
    </message>
    <message>
        <source>Goes to the place %1.</source>
        <translation>Gaat naar de plek %1.</translation>
    </message>
    <message>
        <source>there is no time for the reminder</source>
        <translation>er is geen tijd voor de herinnering</translation>
    </message>
    <message>
        <source>the time of the reminder is not a time of day</source>
        <translation>de tijd van de herinnering is geen tijdstip</translation>
    </message>
    <message>
        <source>a reminder cannot be at midnight itself: choose 00:01 or later</source>
        <translation>een herinnering kan niet precies om middernacht zijn: kies 00:01 of later</translation>
    </message>
    <message>
        <source>there are no words for the robot to say</source>
        <translation>er zijn geen woorden die de robot moet zeggen</translation>
    </message>
    <message>
        <source>the robot can say it again after at most 12 hours</source>
        <translation>de robot kan het hoogstens na 12 uur nog een keer zeggen</translation>
    </message>
    <message>
        <source>Every day</source>
        <translation>Elke dag</translation>
    </message>
    <message>
        <source>On %1</source>
        <translation>Op %1</translation>
    </message>
    <message>
        <source>(no time)</source>
        <translation>(geen tijd)</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>%1 zeggen</translation>
    </message>
    <message>
        <source>%1 at %2: %3.</source>
        <translation>%1 om %2: %3.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> en </translation>
    </message>
    <message>
        <source>If I have not answered, say it again after %1.</source>
        <translation>Als ik niet heb geantwoord, het na %1 nog een keer zeggen.</translation>
    </message>
    <message>
        <source>Re-arms %1 for its next day.</source>
        <translation>Zet %1 weer klaar voor de volgende dag.</translation>
    </message>
    <message>
        <source>Says %1 again when it was not answered.</source>
        <translation>Zegt %1 nog een keer als er geen antwoord kwam.</translation>
    </message>
    <message>
        <source>there is no event to react to</source>
        <translation>er is geen gebeurtenis om op te reageren</translation>
    </message>
    <message>
        <source>(no event)</source>
        <translation>(geen gebeurtenis)</translation>
    </message>
    <message>
        <source> while </source>
        <translation> en tegelijk: </translation>
    </message>
    <message>
        <source>Whenever %1: %2.</source>
        <translation>Telkens als: %1. Dan: %2.</translation>
    </message>
    <message>
        <source>Once each time it happens.</source>
        <translation>Elke keer maar één keer.</translation>
    </message>
    <message>
        <source>there is no condition saying when</source>
        <translation>er is geen voorwaarde die zegt wanneer</translation>
    </message>
    <message>
        <source>If %1: %2.</source>
        <translation>Als: %1. Dan: %2.</translation>
    </message>
    <message>
        <source>Once each time this becomes true.</source>
        <translation>Elke keer maar één keer, wanneer het zover is.</translation>
    </message>
    <message>
        <source>Re-arms %1 once it is over.</source>
        <translation>Zet %1 weer klaar als het voorbij is.</translation>
    </message>
    <message>
        <source>Notices each time it happens, for %1.</source>
        <translation>Merkt voor %1 op, elke keer als het gebeurt.</translation>
    </message>
    <message>
        <source>Repeats %1 every %2.</source>
        <translation>Herhaalt %1 elke %2.</translation>
    </message>
    <message>
        <source>there is no condition saying what must last</source>
        <translation>er is geen voorwaarde die zegt wat moet blijven duren</translation>
    </message>
    <message>
        <source>how long it must last is missing</source>
        <translation>hoe lang het moet duren, ontbreekt</translation>
    </message>
    <message>
        <source>how often to repeat cannot be negative</source>
        <translation>hoe vaak er herhaald wordt, kan niet negatief zijn</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1, al langer dan %2</translation>
    </message>
    <message>
        <source>, and </source>
        <translation>, en </translation>
    </message>
    <message>
        <source>When %1: %2.</source>
        <translation>Als: %1. Dan: %2.</translation>
    </message>
    <message>
        <source>Again every %1 while it is still so.</source>
        <translation>Elke %1 opnieuw, zolang het zo blijft.</translation>
    </message>
    <message>
        <source>Once each time.</source>
        <translation>Elke keer maar één keer.</translation>
    </message>
    <message>
        <source>there is no condition saying when to start reminding</source>
        <translation>er is geen voorwaarde die zegt wanneer het herinneren begint</translation>
    </message>
    <message>
        <source>there is no condition saying when to stop reminding</source>
        <translation>er is geen voorwaarde die zegt wanneer het herinneren stopt</translation>
    </message>
    <message>
        <source>how often to remind is missing</source>
        <translation>hoe vaak er herinnerd moet worden, ontbreekt</translation>
    </message>
    <message>
        <source>Again every %1 until %2.</source>
        <translation>Elke %1 opnieuw, totdat geldt: %2.</translation>
    </message>
    <message>
        <source>I do not remember the house as far back as %1.</source>
        <translation>Zo ver terug (%1) herinner ik mij het huis niet.</translation>
    </message>
    <message>
        <source>%1 has not come yet: choose a time before now (%2).</source>
        <translation>%1 is nog niet gekomen: kies een tijd vóór nu (%2).</translation>
    </message>
    <message>
        <source>it had not done it yet for this occasion</source>
        <translation>het had het deze keer nog niet gedaan</translation>
    </message>
    <message>
        <source>it had already done it for this occasion (it does it again once the occasion is over)</source>
        <translation>het had het deze keer al gedaan (het doet het opnieuw als het voorbij is)</translation>
    </message>
    <message>
        <source>it had already done it for this occasion</source>
        <translation>het had het deze keer al gedaan</translation>
    </message>
    <message>
        <source>At %1 everything it waits for was true, so it could run.</source>
        <translation>Om %1 was alles vervuld waar het op wacht, dus het kon lopen.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>At %1 it did not run because: %2.</source>
        <translation>Om %1 liep het niet omdat: %2.</translation>
    </message>
    <message>
        <source>At %1 you had not taught me %2 yet.</source>
        <translation>Om %1 had u mij %2 nog niet geleerd.</translation>
    </message>
    <message>
        <source>%1 has no behaviour of its own to look at.</source>
        <translation>%1 heeft geen eigen gedrag om te bekijken.</translation>
    </message>
    <message>
        <source>it was not so that %1</source>
        <translation>dit was niet zo: %1</translation>
    </message>
    <message>
        <source>there is no file name to save to</source>
        <translation>er is geen bestandsnaam om in op te slaan</translation>
    </message>
    <message>
        <source>“%1” could not be written (%2). Choose a folder you may write to.</source>
        <translation>“%1” kon niet worden geschreven (%2). Kies een map waarin u mag schrijven.</translation>
    </message>
    <message>
        <source>“%1” could not be written completely (%2); nothing was changed.</source>
        <translation>“%1” kon niet helemaal worden geschreven (%2); er is niets veranderd.</translation>
    </message>
    <message>
        <source>the behaviour&apos;s name</source>
        <translation>de naam van de taak</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1: it is not a place the robot may stand</source>
        <translation>de robot kan niet naar %1: daar mag de robot niet staan</translation>
    </message>
    <message>
        <source>the skill&apos;s name</source>
        <translation>de naam van de vaardigheid</translation>
    </message>
    <message>
        <source>the days of the reminder must be from Monday to Sunday</source>
        <translation>de dagen van de herinnering moeten van maandag tot zondag zijn</translation>
    </message>
    <message>
        <source>how long it must last can be at most a year</source>
        <translation>hoe lang het moet duren, kan hoogstens een jaar zijn</translation>
    </message>
    <message>
        <source>how often to repeat can be at most once a year</source>
        <translation>hoe vaak er herhaald wordt, kan hoogstens eens per jaar zijn</translation>
    </message>
    <message>
        <source>how often to remind can be at most once a year</source>
        <translation>hoe vaak er herinnerd wordt, kan hoogstens eens per jaar zijn</translation>
    </message>
    <message>
        <source>%1 is empty: please type a few words</source>
        <translation>%1 is leeg: typ een paar woorden</translation>
    </message>
    <message>
        <source>%1 is too long (%2 letters): please use at most %3</source>
        <translation>%1 is te lang (%2 tekens): gebruik hoogstens %3</translation>
    </message>
    <message>
        <source>%1 has a character that cannot be shown (such as a NUL or a control character): please type it again</source>
        <translation>%1 bevat een teken dat niet kan worden getoond (zoals een NUL- of stuurteken): typ het opnieuw</translation>
    </message>
    <message>
        <source>the words to say are too long (%1 letters): please use at most %2</source>
        <translation>de woorden zijn te lang (%1 tekens): gebruik hoogstens %2</translation>
    </message>
    <message>
        <source>the words to say have a character that cannot be said (such as a NUL or a control character): please type them again</source>
        <translation>de woorden bevatten een teken dat niet kan worden uitgesproken (zoals een NUL- of stuurteken): typ ze opnieuw</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its conditions is missing</source>
        <translation>het gedrag %1 kon niet worden gemaakt: een van de voorwaarden ontbreekt</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its steps is missing</source>
        <translation>het gedrag %1 kon niet worden gemaakt: een van de stappen ontbreekt</translation>
    </message>
    <message>
        <source>skills may run other skills at most %1 deep, but %2 … goes %3 deep</source>
        <translation>vaardigheden mogen andere vaardigheden hoogstens %1 niveaus diep uitvoeren, maar %2 … gaat %3 niveaus diep</translation>
    </message>
    <message>
        <source>there are two skills called %1</source>
        <translation>er zijn twee vaardigheden met de naam %1</translation>
    </message>
    <message>
        <source>%1 has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type it again</source>
        <translation>%1 bevat een onzichtbaar teken of een teken dat de schrijfrichting omdraait (zoals een spatie zonder breedte of een rechts-naar-links-overschrijving): typ het opnieuw</translation>
    </message>
    <message>
        <source>the words to say have an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type them again</source>
        <translation>de woorden om te zeggen bevatten een onzichtbaar teken of een teken dat de schrijfrichting omdraait (zoals een spatie zonder breedte of een rechts-naar-links-overschrijving): typ ze opnieuw</translation>
    </message>
    <message>
        <source>“%1” is being tested</source>
        <translation>„%1” wordt getest</translation>
    </message>
    <message>
        <source>the sensor %1</source>
        <translation>de sensor %1</translation>
    </message>
    <message>
        <source>the place %1</source>
        <translation>de plek %1</translation>
    </message>
    <message>
        <source>the room %1</source>
        <translation>de kamer %1</translation>
    </message>
    <message>
        <source>the skill %1</source>
        <translation>de vaardigheid %1</translation>
    </message>
    <message>
        <source>%1 (used by %2)</source>
        <translation>%1 (gebruikt door %2)</translation>
    </message>
    <message>
        <source>it failed</source>
        <translation>het is mislukt</translation>
    </message>
    <message>
        <source>OK, I&apos;ve done it</source>
        <translation>Oké, ik heb het gedaan</translation>
    </message>
    <message>
        <source>Not now</source>
        <translation>Nu niet</translation>
    </message>
    <message>
        <source>Does not say %1 again: it was answered “%2”.</source>
        <translation>Zegt %1 niet nog eens: er is geantwoord met „%2”.</translation>
    </message>
    <message>
        <source>Notes the answer “%1” to %2: it is said again as taught.</source>
        <translation>Noteert het antwoord „%1” op %2: het wordt nog eens gezegd zoals geleerd.</translation>
    </message>
</context>
<context>
    <name>ts::Conditions</name>
    <message>
        <source>“%1”</source>
        <comment>quotation marks around a name or words</comment>
        <translation>“%1”</translation>
    </message>
    <message>
        <source>%1 has been %2 for more than %3</source>
        <translation>%1 is al langer dan %3 %2</translation>
    </message>
    <message>
        <source>either %1</source>
        <translation>ofwel %1</translation>
    </message>
    <message>
        <source>, or </source>
        <translation>, of </translation>
    </message>
    <message>
        <source>%1 is not %2</source>
        <translation>%1 is niet %2</translation>
    </message>
    <message>
        <source>it is not so that %1</source>
        <translation>het geldt niet: %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>not %1</source>
        <translation>niet %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>boven %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>onder %1</translation>
    </message>
    <message>
        <source>%1 is %2</source>
        <translation>%1 is %2</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>de persoon</translation>
    </message>
    <message>
        <source>not </source>
        <translation>niet </translation>
    </message>
    <message>
        <source>the morning</source>
        <translation>ochtend</translation>
    </message>
    <message>
        <source>the afternoon</source>
        <translation>middag</translation>
    </message>
    <message>
        <source>the evening</source>
        <translation>avond</translation>
    </message>
    <message>
        <source>night</source>
        <translation>nacht</translation>
    </message>
    <message>
        <source>it is %1</source>
        <translation>het is %1</translation>
    </message>
    <message>
        <source>it is after %1</source>
        <translation>het is na %1</translation>
    </message>
    <message>
        <source>it is before %1</source>
        <translation>het is voor %1</translation>
    </message>
    <message>
        <source>it is between %1 and %2</source>
        <translation>het is tussen %1 en %2</translation>
    </message>
    <message>
        <source>it is %1 (%2 to %3)</source>
        <translation>het is %1 (%2 tot %3)</translation>
    </message>
    <message>
        <source>it is a %1</source>
        <translation>het is %1</translation>
    </message>
    <message>
        <source>it is a %1 or %2</source>
        <translation>het is %1 of %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>it is any day from %1</source>
        <translation>het is een willekeurige dag vanaf %1</translation>
    </message>
    <message>
        <source>it is one of every %1 days, counting from %2</source>
        <translation>het is elke %1e dag, geteld vanaf %2</translation>
    </message>
    <message>
        <source>the robot</source>
        <translation>de robot</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>in %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>bij %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray</source>
        <translation>het dienblad van de robot</translation>
    </message>
    <message>
        <source>raised</source>
        <comment>the tray</comment>
        <translation>omhoog</translation>
    </message>
    <message>
        <source>lowered</source>
        <comment>the tray</comment>
        <translation>omlaag</translation>
    </message>
    <message>
        <source>full</source>
        <comment>the tray</comment>
        <translation>vol</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>the tray</comment>
        <translation>leeg</translation>
    </message>
    <message>
        <source>%1 was %2 within the last %3</source>
        <translation>%1 was in de laatste %3 %2</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>nergens</translation>
    </message>
    <message>
        <source>on the tray</source>
        <translation>op het dienblad</translation>
    </message>
    <message>
        <source>with the person</source>
        <translation>bij de persoon</translation>
    </message>
</context>
<context>
    <name>ts::Learning</name>
    <message>
        <source>The saved model is damaged: its sensors do not match its rules.</source>
        <translation>Het opgeslagen model is beschadigd: de sensoren passen niet bij de regels.</translation>
    </message>
    <message>
        <source>That activity no longer exists.</source>
        <translation>Die activiteit bestaat niet meer.</translation>
    </message>
    <message>
        <source>Nothing has been recorded yet. Please show me &quot;%1&quot; first.</source>
        <translation>Er is nog niets opgenomen. Laat me eerst “%1” zien.</translation>
    </message>
    <message>
        <source>There is no recording of &quot;%1&quot; yet. Please show it to me first.</source>
        <translation>Er is nog geen opname van “%1”. Laat het me eerst zien.</translation>
    </message>
    <message>
        <source>Everything recorded so far is &quot;%1&quot;, so there is nothing to tell it apart from. Please also record what you are NOT doing, or another activity.</source>
        <translation>Alles wat tot nu toe is opgenomen, is “%1”; er is dus niets om het van te onderscheiden. Neem ook op wat u NIET doet, of een andere activiteit.</translation>
    </message>
    <message>
        <source>This activity has not been learnt yet.</source>
        <translation>Deze activiteit is nog niet geleerd.</translation>
    </message>
    <message>
        <source>The saved model is damaged and cannot be read; please train it again.</source>
        <translation>Het opgeslagen model is beschadigd en kan niet worden gelezen; laat me het opnieuw leren.</translation>
    </message>
    <message>
        <source>Please give the activity a name, such as &quot;Preparing food&quot;.</source>
        <translation>Geef de activiteit een naam, zoals “Eten klaarmaken”.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot;. Please choose another name.</source>
        <translation>Er is al een activiteit met de naam “%1”. Kies een andere naam.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is already the name of a sensor. Please choose another name.</source>
        <translation>“%1” is al de naam van een sensor. Kies een andere naam.</translation>
    </message>
    <message>
        <source>The activity to put &quot;%1&quot; inside no longer exists.</source>
        <translation>De activiteit waarin “%1” moet komen, bestaat niet meer.</translation>
    </message>
    <message>
        <source>Activities can be nested only three levels deep; &quot;%1&quot; would be a fourth level.</source>
        <translation>Activiteiten kunnen maar drie niveaus diep in elkaar zitten; “%1” zou een vierde niveau zijn.</translation>
    </message>
    <message>
        <source>There is no room for another activity; please delete one you no longer need.</source>
        <translation>Er is geen ruimte voor nog een activiteit; verwijder er een die u niet meer nodig hebt.</translation>
    </message>
    <message>
        <source>A recording is already running; finish it first.</source>
        <translation>Er loopt al een opname; rond die eerst af.</translation>
    </message>
    <message>
        <source>What I am not doing</source>
        <translation>Wat ik niet doe</translation>
    </message>
    <message>
        <source>Start showing me the main activity first.</source>
        <translation>Laat me eerst de hoofdactiviteit zien.</translation>
    </message>
    <message>
        <source>A recording of what you are not doing cannot have a sub-activity.</source>
        <translation>Een opname van wat u niet doet, kan geen deelactiviteit hebben.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot; that is not part of &quot;%2&quot;. Please choose another name.</source>
        <translation>Er is al een activiteit met de naam “%1” die geen deel is van “%2”. Kies een andere naam.</translation>
    </message>
    <message>
        <source>Nothing is being recorded.</source>
        <translation>Er wordt niets opgenomen.</translation>
    </message>
    <message>
        <source>Nothing was recorded: the recording ended before any moment was stored. Please start again and carry on for a little while.</source>
        <translation>Er is niets opgenomen: de opname stopte voordat er een ogenblik was opgeslagen. Begin opnieuw en ga even door.</translation>
    </message>
    <message>
        <source>Please give the recording a name.</source>
        <translation>Geef de opname een naam.</translation>
    </message>
    <message>
        <source>That recording no longer exists.</source>
        <translation>Die opname bestaat niet meer.</translation>
    </message>
    <message>
        <source>This recording is still running; finish it first.</source>
        <translation>Deze opname loopt nog; rond die eerst af.</translation>
    </message>
    <message>
        <source>ALWAYS %1 [%2%]</source>
        <comment>a rule without conditions</comment>
        <translation>ALTIJD %1 [%2%]</translation>
    </message>
    <message>
        <source>IF %1 THEN %2 [%3%]</source>
        <comment>a learnt rule</comment>
        <translation>ALS %1 DAN %2 [%3%]</translation>
    </message>
    <message>
        <source> AND </source>
        <comment>between the conditions of a rule</comment>
        <translation> EN </translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Die naam is te lang (%1 tekens). Gebruik een paar woorden, hoogstens %2 tekens.</translation>
    </message>
    <message>
        <source>That name has a character that cannot be shown (such as a NUL or a control character). Please type it again.</source>
        <translation>Die naam bevat een teken dat niet kan worden getoond (zoals een NUL- of stuurteken). Typ hem opnieuw.</translation>
    </message>
    <message>
        <source>That name has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override). Please type it again.</source>
        <translation>Die naam bevat een onzichtbaar teken of een teken dat de schrijfrichting omdraait (zoals een spatie zonder breedte of een rechts-naar-links-overschrijving). Typ hem opnieuw.</translation>
    </message>
    <message>
        <source>not %1</source>
        <comment>the other class of an activity&apos;s model: not that activity</comment>
        <translation>niet %1</translation>
    </message>
    <message>
        <source>OTHERWISE %1 [%2%]</source>
        <comment>when no learnt rule fits</comment>
        <translation>ANDERS %1 [%2%]</translation>
    </message>
    <message>
        <source>The check was stopped.</source>
        <translation>De controle is gestopt.</translation>
    </message>
    <message>
        <source>“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I can check myself on one demonstration while learning from the others.</source>
        <translation>“%1”: ik kan nog niet zeggen hoe goed ik het herken. Laat het me nog één keer zien: dan kan ik mezelf op één demonstratie controleren terwijl ik van de andere leer.</translation>
    </message>
    <message>
        <source>I recognised it every time on what you showed me.</source>
        <translation>Ik herkende het elke keer in wat u me liet zien.</translation>
    </message>
    <message>
        <source>I did not recognise it on what you showed me. Please show me more of it.</source>
        <translation>Ik herkende het niet in wat u me liet zien. Laat me er alstublieft meer van zien.</translation>
    </message>
    <message>
        <source>I hardly ever recognised it on what you showed me. Please show me more of it.</source>
        <translation>Ik herkende het bijna nooit in wat u me liet zien. Laat me er alstublieft meer van zien.</translation>
    </message>
    <message>
        <source>I recognised it nearly every time on what you showed me.</source>
        <translation>Ik herkende het bijna elke keer in wat u me liet zien.</translation>
    </message>
    <message>
        <source>I recognised it 1 time in 10 on what you showed me.</source>
        <translation>Ik herkende het 1 keer op 10 in wat u me liet zien.</translation>
    </message>
    <message>
        <source>I recognised it %1 times in 10 on what you showed me.</source>
        <translation>Ik herkende het %1 keer op 10 in wat u me liet zien.</translation>
    </message>
    <message>
        <source>I often confuse it with “%1”.</source>
        <translation>Ik verwar het vaak met “%1”.</translation>
    </message>
    <message>
        <source>I also thought it was happening 1 time in 10 when you were doing something else.</source>
        <translation>Ik dacht ook 1 keer op 10 dat het gebeurde terwijl u iets anders deed.</translation>
    </message>
    <message>
        <source>I also thought it was happening %1 times in 10 when you were doing something else.</source>
        <translation>Ik dacht ook %1 keer op 10 dat het gebeurde terwijl u iets anders deed.</translation>
    </message>
    <message>
        <source>“%1”: %2</source>
        <translation>“%1”: %2</translation>
    </message>
</context>
<context>
    <name>ts::Planning</name>
    <message>
        <source>I was already at the ?destination</source>
        <translation>ik al bij ?destination was</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are beside it</source>
        <translation>mijn arm ?object niet kan oppakken en u ernaast bent</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are in the room where it is</source>
        <translation>mijn arm ?object niet kan oppakken en u in dezelfde kamer bent</translation>
    </message>
    <message>
        <source>my arm cannot put the ?object down, so you take it from my tray at the ?destination</source>
        <translation>mijn arm ?object niet kan neerzetten; u neemt ?object bij ?destination van mijn dienblad</translation>
    </message>
    <message>
        <source>my tray was full</source>
        <translation>mijn dienblad vol was</translation>
    </message>
    <message>
        <source>nothing I can pick up is left at the ?surface</source>
        <translation>er bij ?surface niets meer ligt dat ik kan oppakken</translation>
    </message>
    <message>
        <source>the ?object can wait for you at the ?table</source>
        <translation>?object bij ?table op u kan wachten</translation>
    </message>
    <message>
        <source>the ?object goes to the ?destination</source>
        <translation>?object naar ?destination moet</translation>
    </message>
    <message>
        <source>the ?object is already at the ?destination</source>
        <translation>?object al bij ?destination is</translation>
    </message>
    <message>
        <source>the ?object is to be carried to the ?table on my tray</source>
        <translation>?object op mijn dienblad naar ?table gebracht moet worden</translation>
    </message>
    <message>
        <source>the ?object was already on my tray</source>
        <translation>?object al op mijn dienblad stond</translation>
    </message>
    <message>
        <source>the ?object was at the ?place</source>
        <translation>?object bij ?place lag</translation>
    </message>
    <message>
        <source>the ?object was here at the ?place</source>
        <translation>?object hier bij ?place lag</translation>
    </message>
    <message>
        <source>the ?object was on my tray</source>
        <translation>?object op mijn dienblad stond</translation>
    </message>
    <message>
        <source>the ?object was still at the ?surface</source>
        <translation>?object nog bij ?surface lag</translation>
    </message>
    <message>
        <source>you already have the ?object</source>
        <translation>u ?object al hebt</translation>
    </message>
    <message>
        <source>you asked for the ?object and you are here</source>
        <translation>u om ?object vroeg en u hier bent</translation>
    </message>
    <message>
        <source>you asked for the ?object at the ?destination</source>
        <translation>u om ?object bij ?destination vroeg</translation>
    </message>
    <message>
        <source>you asked for the ?object</source>
        <translation>u om ?object vroeg</translation>
    </message>
    <message>
        <source>I cannot carry the ?object to the ?table</source>
        <translation>ik kan ?object niet naar ?table dragen</translation>
    </message>
    <message>
        <source>I cannot clear the ?surface</source>
        <translation>ik kan ?surface niet afruimen</translation>
    </message>
    <message>
        <source>I cannot hand you the ?object</source>
        <translation>ik kan u ?object niet aangeven</translation>
    </message>
    <message>
        <source>I cannot put the ?object at the ?destination</source>
        <translation>ik kan ?object niet bij ?destination neerzetten</translation>
    </message>
    <message>
        <source>I cannot take the ?object to the ?destination</source>
        <translation>ik kan ?object niet naar ?destination brengen</translation>
    </message>
    <message>
        <source>the ?object is not anywhere I can reach</source>
        <translation>?object ligt nergens waar ik kan komen</translation>
    </message>
</context>
<context>
    <name>ts::Simulation</name>
    <message>
        <source>Sensor %1 is not something that can be switched.</source>
        <translation>Sensor %1 kan niet aan- of uitgezet worden.</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>staat</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>loopt</translation>
    </message>
    <message>
        <source>sitting</source>
        <translation>zit</translation>
    </message>
    <message>
        <source>lying down</source>
        <translation>ligt</translation>
    </message>
    <message>
        <source>The person cannot get to %1: it is inside a wall or furniture.</source>
        <translation>De persoon kan niet bij %1 komen: die plek ligt in een muur of in een meubel.</translation>
    </message>
    <message>
        <source>The person cannot get to %1 from where they are.</source>
        <translation>De persoon kan vanaf waar die is niet bij %1 komen.</translation>
    </message>
    <message>
        <source>A new movement replaced it.</source>
        <translation>Een nieuwe beweging heeft het vervangen.</translation>
    </message>
    <message>
        <source>A new tray command replaced it.</source>
        <translation>Een nieuwe opdracht voor het dienblad heeft het vervangen.</translation>
    </message>
    <message>
        <source>The robot started saying something else.</source>
        <translation>De robot begon iets anders te zeggen.</translation>
    </message>
    <message>
        <source>There is nothing to say.</source>
        <translation>Er is niets om te zeggen.</translation>
    </message>
    <message>
        <source>There is no such command.</source>
        <translation>Die opdracht bestaat niet.</translation>
    </message>
    <message>
        <source>It was cancelled.</source>
        <translation>Het is geannuleerd.</translation>
    </message>
    <message>
        <source>There is no place %1 in this house.</source>
        <translation>Er is geen plek %1 in dit huis.</translation>
    </message>
    <message>
        <source>The robot cannot go to “%1”: it is a place for the person only.</source>
        <translation>De robot kan niet naar “%1”: die plek is alleen voor de persoon.</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>de persoon</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time: the way was blocked.</source>
        <translation>De robot kon %1 niet op tijd bereiken: de weg was versperd.</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time.</source>
        <translation>De robot kon %1 niet op tijd bereiken.</translation>
    </message>
    <message>
        <source>it is too close to furniture or a wall for the robot to stand there</source>
        <translation>die plek is te dicht bij meubels of een muur om er als robot te kunnen staan</translation>
    </message>
    <message>
        <source>the robot is stuck where it is</source>
        <translation>de robot zit vast</translation>
    </message>
    <message>
        <source>there is no way there wide enough for the robot</source>
        <translation>er is geen weg erheen die breed genoeg is voor de robot</translation>
    </message>
    <message>
        <source>The robot cannot reach %1: %2.</source>
        <translation>De robot kan %1 niet bereiken: %2.</translation>
    </message>
    <message>
        <source>Speaking</source>
        <translation>Spreekt</translation>
    </message>
    <message>
        <source>Waiting for something to do</source>
        <translation>Wacht op een taak</translation>
    </message>
    <message>
        <source>Waiting: the way to %1 is blocked</source>
        <translation>Wacht: de weg naar %1 is versperd</translation>
    </message>
    <message>
        <source>Turning to face the person</source>
        <translation>Draait zich naar de persoon</translation>
    </message>
    <message>
        <source>Arriving at %1</source>
        <translation>Komt aan bij %1</translation>
    </message>
    <message>
        <source>Coming to the person</source>
        <translation>Komt naar de persoon</translation>
    </message>
    <message>
        <source>Going to %1</source>
        <translation>Gaat naar %1</translation>
    </message>
    <message>
        <source>There is nothing to switch there.</source>
        <translation>Daar is niets om aan of uit te zetten.</translation>
    </message>
    <message>
        <source>This robot cannot ask questions.</source>
        <translation>Deze robot kan geen vragen stellen.</translation>
    </message>
    <message>
        <source>The robot started another movement.</source>
        <translation>De robot begon aan een andere beweging.</translation>
    </message>
    <message>
        <source>The robot asked something else.</source>
        <translation>De robot vroeg iets anders.</translation>
    </message>
    <message>
        <source>This is not a signal.</source>
        <translation>Dit is geen signaal.</translation>
    </message>
    <message>
        <source>The robot is not asking anything.</source>
        <translation>De robot vraagt niets.</translation>
    </message>
    <message>
        <source>There is no answer %1: the robot offers %2.</source>
        <translation>Er is geen antwoord %1: de robot biedt er %2.</translation>
    </message>
    <message>
        <source>This is the real house: I only show its things. Switch the %1 itself.</source>
        <translation>Dit is het echte huis: ik laat de dingen alleen zien. Zet %1 zelf aan of uit.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot sit them down.</source>
        <translation>Dit is het echte huis: de persoon wordt niet gesimuleerd, dus ik kan hem niet laten zitten.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot walk them.</source>
        <translation>Dit is het echte huis: de persoon wordt niet gesimuleerd, dus ik kan hem niet laten lopen.</translation>
    </message>
    <message>
        <source>it is on my tray</source>
        <translation>het staat op mijn dienblad</translation>
    </message>
    <message>
        <source>you have it</source>
        <translation>u hebt het</translation>
    </message>
    <message>
        <source>it is at the %1</source>
        <translation>het ligt bij de %1</translation>
    </message>
    <message>
        <source>nobody knows where it is</source>
        <translation>niemand weet waar het is</translation>
    </message>
    <message>
        <source>there is no such object in the house</source>
        <translation>zo&apos;n voorwerp is er niet in het huis</translation>
    </message>
    <message>
        <source>my arm cannot pick up the %1</source>
        <translation>mijn arm kan %1 niet oppakken</translation>
    </message>
    <message>
        <source>the %1 is not here: %2</source>
        <translation>%1 is hier niet: %2</translation>
    </message>
    <message>
        <source>my tray is full</source>
        <translation>mijn dienblad is vol</translation>
    </message>
    <message>
        <source>the %1 is not on my tray</source>
        <translation>%1 staat niet op mijn dienblad</translation>
    </message>
    <message>
        <source>I am not at a place where I can put it down</source>
        <translation>ik ben niet op een plek waar ik het kan neerzetten</translation>
    </message>
    <message>
        <source>my arm cannot lift the %1 off the tray</source>
        <translation>mijn arm kan %1 niet van het dienblad tillen</translation>
    </message>
    <message>
        <source>Here is the %1.</source>
        <translation>Hier is %1.</translation>
    </message>
    <message>
        <source>Please put the %1 on my tray.</source>
        <translation>Zet %1 alstublieft op mijn dienblad.</translation>
    </message>
    <message>
        <source>you did not take the %1</source>
        <translation>u hebt %1 niet aangenomen</translation>
    </message>
    <message>
        <source>nobody put the %1 on my tray</source>
        <translation>niemand heeft %1 op mijn dienblad gezet</translation>
    </message>
    <message>
        <source>there is no object %1 in the house</source>
        <translation>er is geen voorwerp %1 in het huis</translation>
    </message>
    <message>
        <source>you already hold the %1</source>
        <translation>u houdt %1 al vast</translation>
    </message>
    <message>
        <source>the robot&apos;s tray is full</source>
        <translation>het dienblad van de robot is vol</translation>
    </message>
    <message>
        <source>there is no place %1 in the house</source>
        <translation>er is geen plek %1 in het huis</translation>
    </message>
    <message>
        <source>On my screen:</source>
        <translation>Op mijn scherm:</translation>
    </message>
    <message>
        <source>%1 is not holding anything.</source>
        <translation>%1 houdt niets vast.</translation>
    </message>
    <message>
        <source>Things can be put down on a table, a worktop, a desk or a shelf.</source>
        <translation>Dingen kunnen worden neergezet op een tafel, een aanrecht, een bureau of een plank.</translation>
    </message>
    <message>
        <source>This robot has no arm for objects.</source>
        <translation>Deze robot heeft geen arm voor voorwerpen.</translation>
    </message>
</context>
<context>
    <name>ts::Skills</name>
    <message>
        <source>come to me</source>
        <translation>naar mij toe komen</translation>
    </message>
    <message>
        <source>lower the tray if it is empty</source>
        <translation>het dienblad omlaag doen als het leeg is</translation>
    </message>
</context>
<context>
    <name>ts::Store</name>
    <message>
        <source>removing the oldest pictures of the history</source>
        <translation>de oudste afbeeldingen van de geschiedenis verwijderen</translation>
    </message>
    <message>
        <source>noting whether the message to %1 was delivered</source>
        <translation>vastleggen of het bericht aan %1 is bezorgd</translation>
    </message>
    <message>
        <source>writing the history</source>
        <translation>de geschiedenis schrijven</translation>
    </message>
    <message>
        <source>removing an activity made for a recording that did not start</source>
        <translation>een activiteit verwijderen die gemaakt was voor een opname die niet begon</translation>
    </message>
    <message>
        <source>removing an empty recording</source>
        <translation>een lege opname verwijderen</translation>
    </message>
    <message>
        <source>removing an activity made for an empty recording</source>
        <translation>een activiteit verwijderen die gemaakt was voor een lege opname</translation>
    </message>
    <message>
        <source>recording what the person shows</source>
        <translation>opnemen wat de persoon laat zien</translation>
    </message>
    <message>
        <source>saving sensor %1</source>
        <translation>sensor %1 opslaan</translation>
    </message>
    <message>
        <source>loading the behaviours again</source>
        <translation>de gedragingen opnieuw laden</translation>
    </message>
    <message>
        <source>saving the house&apos;s time</source>
        <translation>de tijd van het huis opslaan</translation>
    </message>
    <message>
        <source>recognising the activities</source>
        <translation>de activiteiten herkennen</translation>
    </message>
    <message>
        <source>preparing the database</source>
        <translation>de database voorbereiden</translation>
    </message>
    <message>
        <source>undoing a change that failed</source>
        <translation>een mislukte wijziging ongedaan maken</translation>
    </message>
    <message>
        <source>thinning the old sensor log</source>
        <translation>het oude sensorlogboek uitdunnen</translation>
    </message>
    <message>
        <source>saving the sensor changes that waited for a busy database</source>
        <translation>de sensorwijzigingen opslaan die op een bezette database wachtten</translation>
    </message>
    <message>
        <source>reading the sensors again after a change was undone</source>
        <translation>de sensoren opnieuw lezen nadat een wijziging ongedaan is gemaakt</translation>
    </message>
    <message>
        <source>switching off the appliances whose time is up</source>
        <translation>de apparaten uitzetten waarvan de tijd om is</translation>
    </message>
    <message>
        <source>The house&apos;s places could not be read: %1</source>
        <translation>De plekken van het huis konden niet worden gelezen: %1</translation>
    </message>
    <message>
        <source>The house&apos;s sensors could not be read: %1</source>
        <translation>De sensoren van het huis konden niet worden gelezen: %1</translation>
    </message>
    <message>
        <source>sending sensor %1 to the home&apos;s broker</source>
        <translation>sensor %1 naar de MQTT-server van het huis sturen</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is going offline</source>
        <translation>de MQTT-server melden dat het huis offline gaat</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is online</source>
        <translation>de MQTT-server melden dat het huis online is</translation>
    </message>
    <message>
        <source>telling the robot to stop</source>
        <translation>de robot vragen te stoppen</translation>
    </message>
    <message>
        <source>passing on the robot&apos;s command</source>
        <translation>het commando van de robot doorgeven</translation>
    </message>
</context>
<context>
    <name>ts::Time</name>
    <message>
        <source>Monday</source>
        <translation>maandag</translation>
    </message>
    <message>
        <source>Tuesday</source>
        <translation>dinsdag</translation>
    </message>
    <message>
        <source>Wednesday</source>
        <translation>woensdag</translation>
    </message>
    <message>
        <source>Thursday</source>
        <translation>donderdag</translation>
    </message>
    <message>
        <source>Friday</source>
        <translation>vrijdag</translation>
    </message>
    <message>
        <source>Saturday</source>
        <translation>zaterdag</translation>
    </message>
    <message>
        <source>Sunday</source>
        <translation>zondag</translation>
    </message>
    <message>
        <source>Mondays</source>
        <translation>maandagen</translation>
    </message>
    <message>
        <source>Tuesdays</source>
        <translation>dinsdagen</translation>
    </message>
    <message>
        <source>Wednesdays</source>
        <translation>woensdagen</translation>
    </message>
    <message>
        <source>Thursdays</source>
        <translation>donderdagen</translation>
    </message>
    <message>
        <source>Fridays</source>
        <translation>vrijdagen</translation>
    </message>
    <message>
        <source>Saturdays</source>
        <translation>zaterdagen</translation>
    </message>
    <message>
        <source>Sundays</source>
        <translation>zondagen</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 en %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>1 second</source>
        <translation>1 seconde</translation>
    </message>
    <message>
        <source>%1 seconds</source>
        <translation>%1 seconden</translation>
    </message>
    <message>
        <source>1 minute</source>
        <translation>1 minuut</translation>
    </message>
    <message>
        <source>%1 minutes</source>
        <translation>%1 minuten</translation>
    </message>
    <message>
        <source>1 hour</source>
        <translation>1 uur</translation>
    </message>
    <message>
        <source>%1 hours</source>
        <translation>%1 uur</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 dag</translation>
    </message>
    <message>
        <source>%1 days</source>
        <translation>%1 dagen</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>hours and minutes: 2 hours 30 minutes</comment>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>This house was last run until %1, later than the start, %2: time has moved backwards, so what happened after %2 is ignored.</source>
        <translation>Dit huis liep het laatst tot %1, later dan het begin, %2: de tijd is teruggegaan, dus wat er na %2 gebeurde, wordt genegeerd.</translation>
    </message>
</context>
<context>
    <name>ts::Values</name>
    <message>
        <source>On</source>
        <translation>aan</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>uit</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>open</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>dicht</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>bezet</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>vrij</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>aan het lopen</translation>
    </message>
    <message>
        <source>Flushing</source>
        <translation>aan het doorspoelen</translation>
    </message>
    <message>
        <source>Ringing</source>
        <translation>aan het rinkelen</translation>
    </message>
    <message>
        <source>Raised</source>
        <translation>omhoog</translation>
    </message>
    <message>
        <source>Lowered</source>
        <translation>omlaag</translation>
    </message>
    <message>
        <source>Full</source>
        <translation>vol</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>leeg</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>No</source>
        <translation>nee</translation>
    </message>
    <message>
        <source>True</source>
        <translation>waar</translation>
    </message>
    <message>
        <source>False</source>
        <translation>onwaar</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourFiles</name>
    <message>
        <source>The behaviours could not be exported: %1</source>
        <translation>Het gedrag kon niet worden geëxporteerd: %1</translation>
    </message>
    <message>
        <source>The behaviours could not be written to %1: %2</source>
        <translation>Het gedrag kon niet naar %1 worden geschreven: %2</translation>
    </message>
    <message>
        <source>The behaviours were saved in %1.</source>
        <translation>Het gedrag is opgeslagen in %1.</translation>
    </message>
    <message>
        <source>Nothing was imported: %1</source>
        <translation>Er is niets geïmporteerd: %1</translation>
    </message>
    <message>
        <source>Nothing was imported: this house lacks what these behaviours use:
%1</source>
        <translation>Er is niets geïmporteerd: dit huis mist wat dit gedrag gebruikt:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n behaviour(s) and skill(s) from %1.</source>
        <translation>
            <numerusform>%n gedrag of vaardigheid geïmporteerd uit %1.</numerusform>
            <numerusform>%n gedragingen en vaardigheden geïmporteerd uit %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation>Aan: dit doe ik. Klik om het uit te zetten.</translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation>Uit: dit doe ik nu niet. Klik om het aan te zetten.</translation>
    </message>
    <message>
        <source>on</source>
        <translation>aan</translation>
    </message>
    <message>
        <source>off</source>
        <translation>uit</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Aan</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Naam</translation>
    </message>
    <message>
        <source>What I do</source>
        <translation>Wat ik doe</translation>
    </message>
    <message>
        <source>I cannot use this behaviour any more: %1</source>
        <translation>Ik kan dit gedrag niet meer gebruiken: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation>Wat ik geleerd heb</translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation>Ik heb nog niets geleerd. Druk op “Leer me iets nieuws” om te beginnen.</translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation>&amp;Wijzigen</translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation>De gekozen taak openen om die te wijzigen</translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation>Nu &amp;uitproberen</translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation>Ik voer de gekozen taak nu uit in het huis, zodat u kunt kijken</translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation>Ve&amp;rgeten</translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation>Ik stop met de gekozen taak en vergeet die</translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation>Vergeten?</translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation>Zal ik “%1” vergeten? Ik doe het dan niet meer, en het kan niet worden teruggehaald.</translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation>Ik ben “%1” vergeten.</translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation>Kijk in het huis: ik doe nu “%1”.</translation>
    </message>
    <message>
        <source>Only when you tell me (s&amp;kills):</source>
        <translation>Alleen als u het zegt (&amp;vaardigheden):</translation>
    </message>
    <message>
        <source>What I do only when you tell me</source>
        <translation>Wat ik alleen doe als u het zegt</translation>
    </message>
    <message>
        <source>D&amp;o it now</source>
        <translation>Doe het &amp;nu</translation>
    </message>
    <message>
        <source>I do the selected skill now, in the house, so you can watch</source>
        <translation>Ik doe de gekozen vaardigheid nu, in het huis, zodat u kunt kijken</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, dan </translation>
    </message>
    <message>
        <source>First choose, in the list, what I should do.</source>
        <translation>Kies eerst in de lijst wat ik moet doen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation>of %1</translation>
    </message>
    <message>
        <source>and %1</source>
        <translation>en %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation>nog niet geleerd</translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation>%1 %: ja, ik denk dat u dit nu doet</translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation>%1 %: ik denk niet dat u dit nu doet</translation>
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
        <translation>Hoe zeker ik was in de laatste minuten</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation>1 minuut geleden</translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation>%1 minuten geleden</translation>
    </message>
    <message>
        <source>now</source>
        <translation>nu</translation>
    </message>
</context>
<context>
    <name>ts::gui::DiaryPanel</name>
    <message>
        <source>At this time (a reminder)</source>
        <translation>Op dit tijdstip (een herinnering)</translation>
    </message>
    <message>
        <source>After this time</source>
        <translation>Na dit tijdstip</translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation>Voor dit tijdstip</translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation>Tussen twee tijdstippen</translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation>’s Ochtends</translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation>’s Middags</translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation>’s Avonds</translation>
    </message>
    <message>
        <source>At night</source>
        <translation>’s Nachts</translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation>Alleen op bepaalde dagen</translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation>bijvoorbeeld 17:00</translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation>Typ een tijd zoals 17:00 of 12:30</translation>
    </message>
    <message>
        <source>and</source>
        <translation>en</translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation>bijvoorbeeld 18:00</translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation>niet opnieuw herinneren</translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation>Als u niet hebt geantwoord, zeg ik het na deze tijd nog een keer</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Wa&amp;nneer:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>Ti&amp;jdstip:</translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation>Op deze dagen
(niets aangevinkt: elke dag):</translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation>Opnieuw herinn&amp;eren na:</translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation>Typ de tijd, bijvoorbeeld 17:00.</translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation>De tijd “%1” bestaat niet op de klok. Typ hem zoals 17:00 of 12:30.</translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation>De twee tijden zijn gelijk. Geef een begintijd en een latere eindtijd.</translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation>Vink de dagen aan.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DoingPanel</name>
    <message>
        <source>When I &amp;see you:</source>
        <translation>Als ik u &amp;zie bij:</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation>U hebt me nog niets laten zien van wat u doet. Laat me bij “Laat het me zien” in het hoofdvenster bijvoorbeeld zien hoe u eten klaarmaakt; dan verschijnt het hier.</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>“%1”</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation>U hebt me nog niets laten zien van wat u doet, dus ik kan er niet op wachten.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation>Zeggen: %1</translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation>Nieuwe taak</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation>Leer me eerst ten minste één ding dat ik moet doen.</translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation>Zeg me wanneer ik het moet doen, of kies “Alleen als u het mij zegt”.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation>Een herinnering op een tijdstip kan nog niet met andere voorwaarden worden gecombineerd. Verwijder de andere voorwaarden, of leer ze me als een aparte taak.</translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation>Voor een herinnering heb ik woorden nodig om te zeggen. Ga terug en voeg een stap “Iets zeggen” toe.</translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation>Bij een herinnering zeg ik de woorden als laatste. Ga terug en zet de stap “Iets zeggen” aan het eind.</translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation>Voorwaarden die met “of” verbonden zijn, moeten dezelfde tijdsaanduiding hebben.</translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation>In een taak kan maar één tijdsduur worden gebruikt. Geef bij elke “langer dan” dezelfde tijd.</translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation>Maar één ding kan “zodra het gebeurt” zijn. De andere kunnen “zolang het zo is” zijn.</translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation>“Zodra het gebeurt” en “langer dan” kunnen niet samen worden gebruikt.</translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation>Deze taak is in de technische weergave gemaakt; daar kan die ook worden gewijzigd.</translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation>elke dag om %1</translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation>op %1 om %2</translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation>, en na %1 nog een keer als ik niet heb geantwoord</translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation>%1 – zodra het gebeurt</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1, al langer dan %2</translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation>, en zolang het duurt elke %1 opnieuw</translation>
    </message>
    <message>
        <source>It is so already: “%1” waits until it changes and becomes so again. If you mean “while it is so”, choose that.</source>
        <translation>Het is al zo: „%1” wacht tot het verandert en weer zo wordt. Bedoelt u „zolang het zo is”, kies dat dan.</translation>
    </message>
    <message>
        <source>“%1” is always so: it does not change when I do it.</source>
        <translation>„%1” is altijd zo: het verandert niets aan wanneer ik het doe.</translation>
    </message>
    <message>
        <source>You taught me “%1” twice; once is enough.</source>
        <translation>U hebt me „%1” twee keer geleerd; één keer is genoeg.</translation>
    </message>
    <message>
        <source>“%1” and “%2” are both moments: they will almost never happen at the same time, so I would hardly ever do it. Make one of them “while it is so” or “at some time within the last”.</source>
        <translation>„%1” en „%2” zijn allebei momenten: ze gebeuren bijna nooit tegelijk, dus ik zou het bijna nooit doen. Maak er één „zolang het zo is” of „ergens in de laatste”.</translation>
    </message>
    <message>
        <source>“%1” lasts only a moment: together with other conditions I would hardly ever find them all so. Choose “the moment it happens” or “at some time within the last”.</source>
        <translation>„%1” duurt maar even: samen met andere voorwaarden zou ik ze bijna nooit allemaal zo vinden. Kies „op het moment dat het gebeurt” of „ergens in de laatste”.</translation>
    </message>
    <message>
        <source>“%1” is either so or not, so this is always true: I would do it all the time.</source>
        <translation>„%1” is zo of niet, dus dit is altijd waar: ik zou het de hele tijd doen.</translation>
    </message>
    <message>
        <source>“%1” cannot be two things at once, so I would never do it.</source>
        <translation>„%1” kan niet twee dingen tegelijk zijn, dus ik zou het nooit doen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation>stap leren</translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation>stap verwijderen</translation>
    </message>
    <message>
        <source>move a step</source>
        <translation>stap verplaatsen</translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation>voorwaarde leren</translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation>voorwaarde verwijderen</translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation>alleen op verzoek</translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation>niet alleen op verzoek</translation>
    </message>
    <message>
        <source>name it</source>
        <translation>naam geven</translation>
    </message>
    <message>
        <source>change a step</source>
        <translation>een stap wijzigen</translation>
    </message>
    <message>
        <source>change a condition</source>
        <translation>een voorwaarde wijzigen</translation>
    </message>
</context>
<context>
    <name>ts::gui::FetchDetails</name>
    <message>
        <source>Choose one of the things in the house</source>
        <translation>Kies een van de voorwerpen in het huis</translation>
    </message>
    <message>
        <source>Choose where in the house it should go</source>
        <translation>Kies waar in het huis het heen moet</translation>
    </message>
    <message>
        <source>What should I &amp;take?</source>
        <translation>Wat moet ik &amp;wegbrengen?</translation>
    </message>
    <message>
        <source>&amp;Where should I take it?</source>
        <translation>&amp;Waar moet ik het heen brengen?</translation>
    </message>
    <message>
        <source>I put it down there, or hand it over there when my arm cannot.</source>
        <translation>Ik zet het daar neer, of geef het daar aan als mijn arm het niet kan.</translation>
    </message>
    <message>
        <source>To which &amp;table?</source>
        <translation>Naar welke &amp;tafel?</translation>
    </message>
    <message>
        <source>I carry it on my tray; what my arm cannot pick up, you put on my tray.</source>
        <translation>Ik draag het op mijn dienblad; wat mijn arm niet kan pakken, zet u op mijn dienblad.</translation>
    </message>
    <message>
        <source>What should I &amp;bring you?</source>
        <translation>Wat moet ik u &amp;brengen?</translation>
    </message>
    <message>
        <source>I look for it where it is at the time, and bring it to wherever you are.</source>
        <translation>Ik zoek het waar het op dat moment is en breng het naar waar u bent.</translation>
    </message>
    <message>
        <source>What should I carr&amp;y?</source>
        <translation>Wat moet ik d&amp;ragen?</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation>Begonnen met “%1”</translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation>Gestopt met “%1”</translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation>“%1” onderbroken voor iets belangrijkers</translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation>“%1” afgerond</translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation>Kon “%1” niet afmaken: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wanneer</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Wat ik gedaan heb</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Waarom</translation>
    </message>
    <message>
        <source> and </source>
        <translation> en </translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>omdat %1</translation>
    </message>
    <message>
        <source>all its steps are done</source>
        <translation>alle stappen zijn gedaan</translation>
    </message>
    <message>
        <source>it had done what it was for</source>
        <translation>het had gedaan waarvoor het was</translation>
    </message>
    <message>
        <source>At %1 on %2: %3.</source>
        <translation>Om %1 op %2: %3.</translation>
    </message>
    <message>
        <source>This is “%1”, which you taught me: %2</source>
        <translation>Dit is “%1”, wat u mij hebt geleerd: %2</translation>
    </message>
    <message>
        <source>It went wrong: %1. Then %2.</source>
        <translation>Het ging mis: %1. Daarna %2.</translation>
    </message>
    <message>
        <source>It stopped because %1.</source>
        <translation>Het stopte omdat %1.</translation>
    </message>
    <message>
        <source>I did it because %1.</source>
        <translation>Ik deed het omdat %1.</translation>
    </message>
    <message>
        <source>This step is %1.</source>
        <translation>Deze stap is %1.</translation>
    </message>
    <message>
        <source>you had not answered the reminder yet</source>
        <translation>u had nog niet op de herinnering geantwoord</translation>
    </message>
    <message>
        <source>you answered “%1”</source>
        <translation>u antwoordde „%1”</translation>
    </message>
    <message>
        <source>Stopped repeating “%1”</source>
        <translation>„%1” wordt niet meer herhaald</translation>
    </message>
    <message>
        <source>Will repeat “%1” as taught</source>
        <translation>Ik herhaal „%1” zoals geleerd</translation>
    </message>
    <message>
        <source>Started “%1” again</source>
        <translation>„%1” opnieuw begonnen</translation>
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
        <translation>gestopt</translation>
    </message>
    <message>
        <source>broken off</source>
        <translation>onderbroken</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>klaar</translation>
    </message>
    <message>
        <source>step</source>
        <translation>stap</translation>
    </message>
    <message>
        <source>went wrong</source>
        <translation>mislukt</translation>
    </message>
    <message>
        <source>Da&amp;y:</source>
        <translation>Dat&amp;um:</translation>
    </message>
    <message>
        <source>◀ &amp;Before</source>
        <translation>◀ Vo&amp;rige</translation>
    </message>
    <message>
        <source>Show the day before</source>
        <translation>De dag ervoor tonen</translation>
    </message>
    <message>
        <source>The day shown</source>
        <translation>De getoonde dag</translation>
    </message>
    <message>
        <source>&amp;After ▶</source>
        <translation>V&amp;olgende ▶</translation>
    </message>
    <message>
        <source>Show the day after</source>
        <translation>De dag erna tonen</translation>
    </message>
    <message>
        <source>T&amp;oday</source>
        <translation>&amp;Vandaag</translation>
    </message>
    <message>
        <source>Show today (in the house&apos;s time)</source>
        <translation>Vandaag tonen (in de tijd van het huis)</translation>
    </message>
    <message>
        <source>Sho&amp;w only:</source>
        <translation>All&amp;een tonen:</translation>
    </message>
    <message>
        <source>Which behaviour to show</source>
        <translation>Welke taak te tonen</translation>
    </message>
    <message>
        <source>Show the robot&apos;s helper ste&amp;ps</source>
        <translation>De hul&amp;pstappen van de robot tonen</translation>
    </message>
    <message>
        <source>Also list the small steps a taught behaviour uses to do things once per occasion</source>
        <translation>Ook de kleine stappen tonen waarmee een aangeleerde taak iets één keer per gelegenheid doet</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Wat ik gedaan heb</translation>
    </message>
    <message>
        <source>The house at that moment</source>
        <translation>Het huis op dat moment</translation>
    </message>
    <message>
        <source>Why, in full</source>
        <translation>Waarom, volledig</translation>
    </message>
    <message>
        <source>Why d&amp;idn&apos;t it do it?…</source>
        <translation>&amp;Waarom is het niet gebeurd?…</translation>
    </message>
    <message>
        <source>Choose a behaviour and a time: I say which of its conditions were not met then</source>
        <translation>Kies een taak en een tijd: ik zeg welke voorwaarden toen niet vervuld waren</translation>
    </message>
    <message>
        <source>E&amp;xport to CSV…</source>
        <translation>E&amp;xporteren naar CSV…</translation>
    </message>
    <message>
        <source>Save the entries listed here as a file a spreadsheet can open</source>
        <translation>De hier getoonde regels opslaan als bestand dat een rekenblad kan openen</translation>
    </message>
    <message>
        <source>All behaviours</source>
        <translation>Alle taken</translation>
    </message>
    <message>
        <source>I did nothing on this day that is listed here.</source>
        <translation>Op deze dag heb ik niets gedaan dat hier getoond wordt.</translation>
    </message>
    <message>
        <source>Choose a line to see the house at that moment and why.</source>
        <translation>Kies een regel om het huis op dat moment te zien, en waarom.</translation>
    </message>
    <message>
        <source>No picture was taken for this moment.</source>
        <translation>Van dit moment is geen afbeelding gemaakt.</translation>
    </message>
    <message>
        <source>date</source>
        <translation>datum</translation>
    </message>
    <message>
        <source>time</source>
        <translation>tijd</translation>
    </message>
    <message>
        <source>behaviour</source>
        <translation>taak</translation>
    </message>
    <message>
        <source>event</source>
        <translation>gebeurtenis</translation>
    </message>
    <message>
        <source>what</source>
        <translation>wat</translation>
    </message>
    <message>
        <source>why</source>
        <translation>waarom</translation>
    </message>
    <message>
        <source>what-the-robot-did-%1.csv</source>
        <translation>wat-de-robot-deed-%1.csv</translation>
    </message>
    <message>
        <source>Export to CSV</source>
        <translation>Exporteren naar CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-bestanden (*.csv);;Alle bestanden (*)</translation>
    </message>
    <message>
        <source>Could not export</source>
        <translation>Exporteren lukte niet</translation>
    </message>
    <message>
        <source>The list was not saved: %1</source>
        <translation>De lijst is niet opgeslagen: %1</translation>
    </message>
    <message>
        <source>Saved 1 line to %1.</source>
        <translation>1 regel opgeslagen in %1.</translation>
    </message>
    <message>
        <source>Saved %1 lines to %2.</source>
        <translation>%1 regels opgeslagen in %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HousePanel</name>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation>Het voorwerp in de ruimte: een deur, een lamp, de tv, een stoel …</translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation>In de r&amp;uimte:</translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation>Het voorw&amp;erp:</translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation>Toe&amp;stand:</translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation>zolang het zo is</translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation>zodra het gebeurt (elke keer één keer)</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>langer dan</translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation>ergens in de laatste</translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation>Voor dingen die maar even duren, zoals de deurbel</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nooit</translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation>Als het dan nog zo is, doe ik het na deze tijd opnieuw. “nooit”: maar één keer.</translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation>    en op&amp;nieuw elke</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Het hele huis</translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation>Kies het voorwerp in de ruimte.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation>Het huis</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Klik op de plek in het huis.</translation>
    </message>
    <message>
        <source>Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation>Klik op het plaatje van een lamp, de tv of een deur om die om te zetten. Klik op de vloer om erheen te lopen, op een stoel om te gaan zitten. Sleep uzelf om te bewegen. Het muiswiel zoomt.</translation>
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
        <translation>Er is geen vertaling naar “%1”.</translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation>De vertaling naar “%1” ontbreekt in dit programma.</translation>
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
        <translation>De robot heeft nog niets gezegd.</translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation>Leer me iets &amp;nieuws</translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation>De robot leren wat hij moet doen, en wanneer (Ctrl+N)</translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation>Wat ik ge&amp;leerd heb</translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation>Wat ik &amp;gedaan heb</translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation>Het &amp;huis nu</translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation>De robot zei: “%1” (om %2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Bestand</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Afsluiten</translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation>&amp;Aanleren</translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation>Leer me iets &amp;nieuws…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>Beel&amp;d</translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation>&amp;Grotere tekst</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>&amp;Kleinere tekst</translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation>Hardop &amp;spreken</translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation>De robot spreekt zijn woorden hardop uit en toont ze ook in de tekstballon</translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation>&amp;Technische details (voor vakmensen)</translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation>Tekstgrootte %1 %</translation>
    </message>
    <message>
        <source>The house now</source>
        <translation>Het huis nu</translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation>Technische details: elk gedrag dat ik uitvoer</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Klik op de plek in het huis.</translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation>Dit doe ik vanaf nu.</translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation>Leer me iets nieuws</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Taal</translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation>Rond eerst “Leer me iets nieuws” af of annuleer het, en kies dan de taal.</translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation>Laat het me &amp;zien</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Instellingen…</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Instellingen opgeslagen.</translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per occasion” so it acts once until its conditions have stopped holding.</source>
        <translation>Elk gedrag dat ik uitvoer, zoals de sjablonen het hebben gemaakt. Dubbelklik op een prioriteit om die te wijzigen (hoger wint); haal het vinkje bij “Onderbreekbaar” weg, zodat niets het kan onderbreken; vink “Eén keer per gelegenheid” aan, zodat het één keer handelt tot de voorwaarden niet meer gelden.</translation>
    </message>
    <message>
        <source>&amp;Messages to carers…</source>
        <translation>&amp;Berichten aan verzorgers…</translation>
    </message>
    <message>
        <source>&amp;Export behaviours…</source>
        <translation>Gedrag &amp;exporteren…</translation>
    </message>
    <message>
        <source>Save the behaviours in a file, to take them to another home</source>
        <translation>Het gedrag in een bestand opslaan, om het mee te nemen naar een ander huis</translation>
    </message>
    <message>
        <source>&amp;Import behaviours…</source>
        <translation>Gedrag i&amp;mporteren…</translation>
    </message>
    <message>
        <source>Add the behaviours of a file another home exported</source>
        <translation>Het gedrag toevoegen uit een bestand dat een ander huis exporteerde</translation>
    </message>
    <message>
        <source>Export behaviours</source>
        <translation>Gedrag exporteren</translation>
    </message>
    <message>
        <source>behaviours.json</source>
        <translation>gedrag.json</translation>
    </message>
    <message>
        <source>Behaviours (*.json)</source>
        <translation>Gedrag (*.json)</translation>
    </message>
    <message>
        <source>Import behaviours</source>
        <translation>Gedrag importeren</translation>
    </message>
    <message>
        <source>Teach Me – Show Me: %1 (the real house)</source>
        <translation>Teach Me – Show Me: %1 (het echte huis)</translation>
    </message>
    <message>
        <source>When the house started</source>
        <translation>Bij het starten van het huis</translation>
    </message>
    <message>
        <source>The house has started. Please note:</source>
        <translation>Het huis is gestart. Let op:</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (teachshow simulate lists them all).</source>
        <translation>
            <numerusform>… en nog %n (teachshow simulate toont ze allemaal).</numerusform>
            <numerusform>… en nog %n (teachshow simulate toont ze allemaal).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::MessagesDialog</name>
    <message>
        <source>Messages to carers</source>
        <translation>Berichten aan verzorgers</translation>
    </message>
    <message>
        <source>Messages to carers, newest first</source>
        <translation>Berichten aan verzorgers, nieuwste eerst</translation>
    </message>
    <message>
        <source>No messages yet. When a behaviour sends a message to a carer, it shows here.</source>
        <translation>Nog geen berichten. Als een gedrag een bericht naar een verzorger stuurt, staat het hier.</translation>
    </message>
    <message>
        <source>Messages to carers: %1, newest first.</source>
        <translation>Berichten aan verzorgers: %1, nieuwste eerst.</translation>
    </message>
</context>
<context>
    <name>ts::gui::OutboxModel</name>
    <message>
        <source>The messages could not be read: %1</source>
        <translation>De berichten konden niet worden gelezen: %1</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Verzonden</translation>
    </message>
    <message>
        <source>Could not be sent</source>
        <translation>Kon niet worden verzonden</translation>
    </message>
    <message>
        <source>Waiting: no way to send messages is set up</source>
        <translation>Wacht: er is geen manier ingesteld om berichten te verzenden</translation>
    </message>
    <message>
        <source>“%1” asked for it</source>
        <translation>„%1” vroeg erom</translation>
    </message>
    <message>
        <source>To %1: %2</source>
        <translation>Aan %1: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wanneer</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Aan</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Waarom</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlacePanel</name>
    <message>
        <source>you are</source>
        <translation>u bent</translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation>ik (de robot) ben</translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation>Wijs het aan in het huis</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Klik hierop en klik dan op de plek op de tekening van het huis</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>langer dan</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Wa&amp;nneer:</translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation>In of b&amp;ij:</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>in %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>bij %1</translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation>Kies de plek.</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlanPreview</name>
    <message>
        <source>go into the %1</source>
        <translation>de ruimte %1 in gaan</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>naar %1 gaan</translation>
    </message>
    <message>
        <source>come to you</source>
        <translation>naar u toe komen</translation>
    </message>
    <message>
        <source>pick up the %1</source>
        <translation>%1 oppakken</translation>
    </message>
    <message>
        <source>put the %1 down there</source>
        <translation>%1 daar neerzetten</translation>
    </message>
    <message>
        <source>hand you the %1 on my tray</source>
        <translation>u %1 op mijn dienblad aangeven</translation>
    </message>
    <message>
        <source>ask you to put the %1 on my tray</source>
        <translation>u vragen %1 op mijn dienblad te zetten</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 en %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>“%1”: as the house is now I could not, because %2. You can save it all the same: I plan again each time, and the house may have changed by then.</source>
        <translation>„%1”: zoals het huis nu is, zou het niet lukken, omdat %2. U kunt het toch opslaan: ik plan elke keer opnieuw, en het huis kan tegen die tijd veranderd zijn.</translation>
    </message>
    <message>
        <source>“%1”: as the house is now there is nothing to do.</source>
        <translation>„%1”: zoals het huis nu is, is er niets te doen.</translation>
    </message>
    <message>
        <source>%1 …</source>
        <translation>%1 …</translation>
    </message>
    <message>
        <source>“%1”: as the house is now I will %2.</source>
        <translation>„%1”: zoals het huis nu is, zal ik %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::QuestionBar</name>
    <message>
        <source>The robot asks: %1</source>
        <translation>De robot vraagt: %1</translation>
    </message>
    <message>
        <source>Answer the robot: “%1” (Alt+%2)</source>
        <translation>De robot antwoorden: ‘%1’ (Alt+%2)</translation>
    </message>
    <message>
        <source>The robot&apos;s screen offers:</source>
        <translation>Het scherm van de robot biedt aan:</translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation>Wat ik NIET doe</translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation>%1: %2 %3, wordt nog opgenomen</translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation>%1: %2 %3, %4</translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation>Dingen die u deed en die bij geen enkele activiteit horen: zo leer ik ze uit elkaar te houden.</translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation>Een opname van “%1”. Kies deze om de naam te wijzigen of om hem te verwijderen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation>Klopt dit?</translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation>Dit hebt u mij geleerd. Druk op “Terug” om iets te veranderen, of op “Vanaf nu zo doen” als u tevreden bent.</translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation>De naam die ik toon in de lijst van dingen die ik heb geleerd</translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation>&amp;Naam:</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>&amp;Laat de technische details zien</translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation>Voor vakmensen: de gedragingen, geheugenvlaggen en databasequery’s die ik ga gebruiken</translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation>Wat u mij hebt geleerd:</translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation>Als u het mij zegt: %1.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, dan </translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation>Een vaardigheid (gedrag dat door ander gedrag wordt uitgevoerd), zonder voorwaarden vooraf.</translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation>Sjabloon: %1, prioriteit %2, %3</translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation>onderbreekbaar</translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation>niet onderbreekbaar</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Aanleiding</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Voorwaarde vooraf</translation>
    </message>
    <message>
        <source>Also</source>
        <translation>Ook</translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation>Nu opgeslagen als deze gedragingen:</translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation>• %1 (prioriteit %2, %3)</translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation>Geheugenvlaggen (semantische sensoren): %1</translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation>Bij het opslaan maken de sjablonen ook de reset-gedragingen en geheugenvlaggen; de technische weergave in het hoofdvenster toont ze.</translation>
    </message>
    <message>
        <source>Please give it a name, so you can find it in the list (for example “%1”).</source>
        <translation>Geef het een naam, zodat u het in de lijst terugvindt (bijvoorbeeld „%1”).</translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation>De stem van de robot is op deze computer niet te horen; daarom verschijnen zijn woorden in een tekstballon in het huis.</translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation>Wat ik heb geleerd</translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation>Dit zijn de regels waarmee ik elke activiteit herken. Het getal tussen haakjes zegt hoe vaak de regel klopte bij wat u mij hebt laten zien.</translation>
    </message>
    <message>
        <source>The rules</source>
        <translation>De regels</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>&amp;Laat de technische details zien</translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation>Elke regelset van het gebooste C4.5-model, en waarvan het heeft geleerd</translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation>    Geleerd van %1 ogenblikken ervan en %2 andere ogenblikken; gebooste C4.5-regels, %3 rondes:</translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation>    Ronde %1</translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation>Ik heb nog niets geleerd. Laat me een activiteit zien en druk dan op “Leren”.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation>Er is iemand aan de deur</translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation>nergens</translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation>%1: %2 sinds %3</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Ruimte</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Nu</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Sinds</translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>Test of “%1”</source>
        <translation>Proef van “%1”</translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation>u vroeg me het uit te proberen</translation>
    </message>
    <message>
        <source>The real house gave no sensors.</source>
        <translation>Het echte huis gaf geen sensoren.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot go faster.</source>
        <translation>Dit is het echte huis: de tijd is de echte tijd, die kan niet sneller.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot be paused.</source>
        <translation>Dit is het echte huis: de tijd is de echte tijd, die kan niet gepauzeerd worden.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, I cannot jump ahead.</source>
        <translation>Dit is het echte huis: de tijd is de echte tijd, ik kan niet vooruitspringen.</translation>
    </message>
    <message>
        <source>I do not know anything called “%1” any more.</source>
        <translation>Ik ken niets meer dat „%1” heet.</translation>
    </message>
    <message>
        <source>“%1”, as you asked</source>
        <translation>„%1”, zoals u vroeg</translation>
    </message>
    <message>
        <source>you asked me to do it now</source>
        <translation>u vroeg me het nu te doen</translation>
    </message>
    <message>
        <source>Something could not be saved: %1</source>
        <translation>Iets kon niet worden opgeslagen: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::SettingsDialog</name>
    <message>
        <source>forever</source>
        <translation>voor altijd</translation>
    </message>
    <message>
        <source>1 year</source>
        <translation>1 jaar</translation>
    </message>
    <message numerus="yes">
        <source>%n days</source>
        <translation>
            <numerusform>%n dag</numerusform>
            <numerusform>%n dagen</numerusform>
        </translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Instellingen</translation>
    </message>
    <message>
        <source>Older changes of the sensors are thinned out to save room</source>
        <translation>Oudere wijzigingen van de sensoren worden uitgedund om ruimte te sparen</translation>
    </message>
    <message>
        <source>&amp;Keep the detailed sensor log for:</source>
        <translation>Gedetailleerd sensorlogboek &amp;bewaren gedurende:</translation>
    </message>
    <message>
        <source>What you taught me, what you showed me and what I learnt are always kept.</source>
        <translation>Wat u mij hebt geleerd, wat u mij hebt laten zien en wat ik heb geleerd, blijft altijd bewaard.</translation>
    </message>
    <message>
        <source>The choice could not be saved: %1</source>
        <translation>De keuze kon niet worden opgeslagen: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation>Ik ben al aan het leren.</translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation>Druk eerst op “Ik ben klaar”; dan kan ik leren wat u mij hebt laten zien.</translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation>Er is nog niets om te leren: laat me eerst een activiteit zien.</translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation>Het leren is afgebroken. Wat ik al wist, blijft bewaard.</translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation>Ik heb geleerd: %1. Druk op “Test mij” en doe het nog een keer om te zien of ik het herken.</translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation>Deze activiteit wordt opgenomen; rond die eerst af.</translation>
    </message>
    <message>
        <source>I stopped before checking how well I recognise it.</source>
        <translation>Ik ben gestopt voordat ik controleerde hoe goed ik het herken.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation>1 ogenblik</translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation>%1 ogenblikken</translation>
    </message>
    <message>
        <source>Show me</source>
        <translation>Laat het me zien</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Naam wijzigen</translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation>Hoe moet deze activiteit heten?</translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation>Ik leer “%1”… %p %</translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation>Laat me zien wat u doet</translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation>Typ wat u doet, druk op de groene knop en doe het in het huis (zet dingen aan en uit, verplaats de persoon). Druk op de rode knop als u klaar bent.</translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation>Wat doet &amp;u nu?</translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation>bijvoorbeeld: Eten klaarmaken</translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation>Een paar woorden voor wat u doet, zoals “Eten klaarmaken” of “Tv kijken”</translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation>Begin met v&amp;oordoen</translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation>Ik ben &amp;klaar</translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation>Druk hierop als u klaar bent met wat u mij laat zien</translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation>Wat u mij laat zien</translation>
    </message>
    <message>
        <source>For</source>
        <translation>Duur</translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation>Wat u mij nu laat zien</translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation>Opnemen &amp;wat ik NIET doe</translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation>Doe andere dingen in het huis (geen van uw activiteiten), zodat ik ze uit elkaar kan houden</translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation>Wat u mij hebt laten zien</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Opnamen</translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation>Laat me hier &amp;meer van zien</translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation>Neem de gekozen activiteit nog een keer op, zodat ik die beter leer</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>Naam wi&amp;jzigen…</translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation>Geef de gekozen activiteit een andere naam</translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation>Verwijd&amp;eren…</translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation>De gekozen opname verwijderen</translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation>Le&amp;ren</translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation>Elke activiteit leren die u mij hebt laten zien</translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation>Lee&amp;s de regels</translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation>In woorden zien hoe ik elke activiteit herken</translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation>Test m&amp;ij</translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation>Doe een activiteit nog een keer en kijk of ik die herken</translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation>Leren a&amp;fbreken</translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation>Typ eerst wat u binnen “%1” doet, bijvoorbeeld “Warme drank maken”.</translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation>Typ eerst wat u doet, bijvoorbeeld “Eten klaarmaken”.</translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Die naam is te lang (%1 tekens). Gebruik een paar woorden, hoogstens %2 tekens.</translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation>U laat me al drie activiteiten binnen elkaar zien; dieper kan ik niet gaan. Druk eerst op “Ik ben klaar”.</translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation>U hebt me “%1” al laten zien. Wilt u me er meer van laten zien, kies dan hieronder een van de opnamen en druk op “Laat me hier meer van zien”; of typ een andere naam.</translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation>U neemt op wat u NIET doet; druk eerst op “Ik ben klaar”.</translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation>Doe het nu in het huis. Druk op de rode knop als het klaar is.</translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation>wat u niet doet</translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation>“%1” is afgelopen. Ga door, of druk nog een keer op de rode knop.</translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation>Dank u: ik heb %1 van “%2” opgeslagen.</translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation>Doe nu andere dingen in het huis, geen van uw activiteiten. Druk op de rode knop als u klaar bent.</translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation>Typ een naam, bijvoorbeeld “Eten klaarmaken”.</translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation>“%1” heet nu “%2”.</translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation>wat u NIET doet</translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation>Deze opname van “%1” verwijderen? Dit kan niet ongedaan worden gemaakt.</translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation>De opname is verwijderd. Druk op “Leren” om opnieuw te leren van wat er over is.</translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation>Doet &amp;u daarbij nog iets? Typ wat:</translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation>Hierbinnen sta&amp;rten</translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation>Een kleinere activiteit binnen “%1” starten (tot drie niveaus)</translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation>Opnemen wat u in het huis doet</translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation>bijvoorbeeld: Warme drank maken</translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation>Druk hierop als “%1” klaar is</translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation>wat ik NIET doe</translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation>Ik kijk naar wat u doet dat GEEN van uw activiteiten is.</translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation>Ik kijk naar: “%1”.</translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation>Ik kijk naar: “%1”, binnen “%2”.</translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation>Wat ik NIET doe</translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation>Tot nu toe opgeslagen: %1.</translation>
    </message>
    <message>
        <source>Checking what I learnt on what you showed me… %p %</source>
        <translation>Ik controleer wat ik geleerd heb aan wat u me liet zien… %p %</translation>
    </message>
    <message>
        <source>How well I recognise what you showed me (I checked each demonstration with what I learnt from the others):</source>
        <translation>Hoe goed ik herken wat u me liet zien (ik controleerde elke demonstratie met wat ik van de andere leerde):</translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation>Naar een plek gaan</translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation>Naar u toe komen</translation>
    </message>
    <message>
        <source>Say something</source>
        <translation>Iets zeggen</translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation>Mijn dienblad omhoog of omlaag doen</translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation>Even wachten</translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation>Wat ik heb geleerd: “%1”</translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation>Ik rijd naar een plek in het huis die u kiest.</translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation>Ik kom naar u toe, waar u dan ook bent.</translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation>Ik zeg de woorden die u typt, hardop en in een tekstballon.</translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation>Ik doe mijn dienblad omhoog (om iets te dragen) of omlaag.</translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation>Ik wacht even voor de volgende stap.</translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation>Iets wat ik eerder heb geleerd, hier gebruikt als één stap.</translation>
    </message>
    <message>
        <source>Bring me something</source>
        <translation>Mij iets brengen</translation>
    </message>
    <message>
        <source>Take something to a place</source>
        <translation>Iets naar een plek brengen</translation>
    </message>
    <message>
        <source>Carry something to the table</source>
        <translation>Iets naar de tafel dragen</translation>
    </message>
    <message>
        <source>I fetch a thing you choose and hand it to you, wherever it is then.</source>
        <translation>Ik haal een voorwerp dat u kiest en geef het u, waar het dan ook is.</translation>
    </message>
    <message>
        <source>I take a thing you choose to a place you choose and put it down there.</source>
        <translation>Ik breng een voorwerp dat u kiest naar een plek die u kiest en zet het daar neer.</translation>
    </message>
    <message>
        <source>I carry a thing you choose, such as the meal, to a table on my tray.</source>
        <translation>Ik draag een voorwerp dat u kiest, zoals de maaltijd, op mijn dienblad naar een tafel.</translation>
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
        <translation>Leer me iets nieuws</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Volgende</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Terug</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation>Vanaf nu zo &amp;doen</translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation>Door naar de volgende vraag</translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation>Teruggaan en veranderen wat u zei</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Ongedaan maken</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Opnieuw</translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation>“%1” wijzigen</translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation>%1 (vaardigheid)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(geen)</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Gedrag</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Prioriteit</translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation>Onderbreekbaar</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Aan</translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation>Voorwaarden vooraf (SQL)</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Acties</translation>
    </message>
    <message>
        <source>Ticked: after it has run, it waits until its conditions have stopped holding before it runs again. The same message to a carer is sent at most once in 10 minutes in any case.</source>
        <translation>Aangevinkt: nadat het is uitgevoerd, wacht het tot de voorwaarden niet meer gelden voordat het opnieuw wordt uitgevoerd. Hetzelfde bericht aan een zorgverlener wordt hoe dan ook hoogstens één keer per 10 minuten verstuurd.</translation>
    </message>
    <message>
        <source>Once per occasion</source>
        <translation>Eén keer per gelegenheid</translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation>Test mij</translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation>Doe de activiteit nog een keer in het huis. Een balk wordt groen als ik denk dat u die nu doet (meer dan 50 % zeker).</translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation>Ik heb nog geen activiteit geleerd. Laat me er eerst een zien en druk dan op “Leren”.</translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation>Hoe zeker ik was in de laatste %1 minuten:</translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation>&amp;Terug naar voordoen</translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation>Stoppen met testen en teruggaan naar opnemen en leren</translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation>%1 (deel van “%2”)</translation>
    </message>
    <message>
        <source>Why?</source>
        <translation>Waarom?</translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation>De regels achter mijn antwoord over “%1” tonen</translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation>Ik ben voor %1 % zeker van “%2”, omdat:</translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation>geen regel past bij wat er nu gebeurt.</translation>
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
        <translation>Druk op spatie om het om te zetten</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsPanel</name>
    <message>
        <source>&amp;Things in this room:</source>
        <translation>&amp;Dingen in deze kamer:</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Kamer</translation>
    </message>
    <message>
        <source>Things in this room</source>
        <translation>Dingen in deze kamer</translation>
    </message>
    <message>
        <source>Tick a thing to switch it on or open it; Space switches the one selected.</source>
        <translation>Vink iets aan om het aan te zetten of te openen; spatie zet het gekozene om.</translation>
    </message>
    <message>
        <source>Show &amp;names on the house</source>
        <translation>&amp;Namen tonen</translation>
    </message>
    <message>
        <source>Write every thing&apos;s name under its picture</source>
        <translation>De naam van elk ding onder het plaatje zetten</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Het hele huis</translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation>De tijd in het huis</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pauzeren</translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation>De klok in het huis stilzetten (nog een keer drukken om door te gaan)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Werkelijke tijd</translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation>De tijd in het huis loopt %1 keer zo snel</translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation>bijv. 11:59</translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation>Typ een tijd en druk op “Vooruitzetten” om de klok tot die tijd vooruit te zetten</translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation>&amp;Vooruitzetten</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation>  (gepauzeerd)</translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation>“%1” is geen tijd op de klok. Typ hem zoals 11:59 of 17:00.</translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation>De klok is vooruitgezet tot %1.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time</source>
        <translation>Dit is het echte huis: de tijd is de echte tijd</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation>Wat moet ik doen?</translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation>Dit zijn de dingen die ik al kan. Kies er een, vul de details in en druk op “Onthouden”. U kunt me meerdere stappen na elkaar leren.</translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation>Wat ik kan</translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation>Waar moet ik heen?</translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation>Kies een plek in het huis uit de lijst</translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation>Wijs het &amp;aan in het huis</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Klik hierop en klik dan op de plek op de tekening van het huis</translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation>Ik kom naar u toe, waar u dan ook bent.</translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation>Wat moet ik &amp;zeggen?</translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation>Bijvoorbeeld: Het is tijd voor uw medicijnen</translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation>Typ de woorden die ik moet zeggen en druk dan op Enter of “Onthouden”</translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation>Mijn dienblad omhoog doen (om iets te dragen)</translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation>Mijn dienblad omlaag doen</translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation>Wachten:</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>Ont&amp;houden</translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation>Deze stap in mijn geheugen zetten</translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation>Uw stappen, op volgorde</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Omh&amp;oog</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Om&amp;laag</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>Ve&amp;rwijderen</translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation>De gekozen stap vergeten</translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation>Ik &amp;kan:</translation>
    </message>
    <message>
        <source>Details:</source>
        <translation>Bijzonderheden:</translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation>U&amp;w stappen, in de volgorde waarin ik ze doe:</translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation>Ik doe alles wat u mij als “%1” hebt geleerd.</translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation>Daar kan ik niet heen. Kies een van de plekken in de lijst.</translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation>Ik kan “%1” van hieruit niet bereiken: de weg is versperd. Kies een andere plek.</translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation>Kies eerst links een van de dingen die ik kan.</translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation>Kies waar ik heen moet.</translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation>Typ de woorden die ik moet zeggen.</translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation>Dat is geen plek waar ik heen kan. Klik dichter bij een plek (een stoel, de bank, een deuropening) of kies er een uit de lijst.</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation>Leer me ten minste één ding: kies het, vul de details in en druk dan op “Onthouden”.</translation>
    </message>
    <message>
        <source>Those words are too long for me to say (%1 letters). Please use at most %2 letters.</source>
        <translation>Die woorden zijn te lang voor mij om te zeggen (%1 tekens). Gebruik hoogstens %2 tekens.</translation>
    </message>
    <message>
        <source>The words have a character I cannot say (such as a control character). Please type them again.</source>
        <translation>De woorden bevatten een teken dat ik niet kan zeggen (zoals een stuurteken). Typ ze opnieuw.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>&amp;Wijzigen</translation>
    </message>
    <message>
        <source>Put the details above in the place of the step that is selected</source>
        <translation>Zet de gegevens hierboven in de plaats van de gekozen stap</translation>
    </message>
    <message>
        <source>First choose the step to change in the list below.</source>
        <translation>Kies eerst in de lijst hieronder de stap die u wilt wijzigen.</translation>
    </message>
    <message>
        <source>Please choose which thing I should fetch or carry.</source>
        <translation>Kies welk voorwerp ik moet halen of dragen.</translation>
    </message>
    <message>
        <source>Please choose where I should take it.</source>
        <translation>Kies waar ik het heen moet brengen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation>seconden</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>minuten</translation>
    </message>
    <message>
        <source>hours</source>
        <translation>uur</translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation>Wanneer moet ik het doen?</translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation>Kies waardoor ik het moet doen, vul de details in en druk op “Onthouden”. Als u me meerdere dingen leert, wacht ik tot ze allemaal zo zijn.</translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation>Als er iets in huis &amp;gebeurt</translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation>Een deur gaat open, de tv staat aan, de deurbel gaat …</translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation>Als u ergens mee &amp;bezig bent</translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation>Iets wat u mij hebt laten zien bij “Laat het me zien”, zoals eten klaarmaken</translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation>Als u of ik op een &amp;plek zijn</translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation>Waar u bent, of waar ik ben</translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation>Op een t&amp;ijdstip of een dag</translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation>Zoals een agenda: een tijd, bepaalde dagen of een deel van de dag</translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation>&amp;Alleen als u het mij zegt</translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation>Ik leer het als een nieuwe vaardigheid en doe het als u erom vraagt, of als deel van iets anders dat u me leert</translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation>Ik doe het niet uit mezelf. Ik bewaar het in mijn lijst van dingen die ik kan, zodat u het kunt gebruiken in andere dingen die u me leert; en u kunt het me laten doen met “Nu uitproberen” in het hoofdvenster.</translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation>Vink dit aan als deze of de voorwaarde erboven genoeg moet zijn</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>Ont&amp;houden</translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation>Deze voorwaarde in mijn geheugen zetten</translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation>Wanneer ik het doe</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Ve&amp;rwijderen</translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation>De gekozen voorwaarde vergeten</translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation>Ik doe het &amp;wanneer:</translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation>Hoe lang? Geef een tijd die langer is dan nul.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation>Een herinnering op een tijdstip kan nog niet met andere voorwaarden worden gecombineerd. Verwijder eerst de andere, of leer me de herinnering apart.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation>Een herinnering op een tijdstip kan nog niet met andere voorwaarden worden gecombineerd.</translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation>Dat is geen plek die ik ken. Klik dichter bij een plek of kies er een uit de lijst.</translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation>Zeg me wanneer ik het moet doen: kies, vul de details in en druk op “Onthouden”. Of kies “Alleen als u het mij zegt”.</translation>
    </message>
    <message>
        <source>First choose the condition to change in the list below.</source>
        <translation>Kies eerst in de lijst hieronder de voorwaarde die u wilt wijzigen.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>&amp;Wijzigen</translation>
    </message>
    <message>
        <source>Put the details above in the place of the condition that is selected</source>
        <translation>Zet de gegevens hierboven in de plaats van de gekozen voorwaarde</translation>
    </message>
    <message>
        <source>O&amp;r: another way it can be</source>
        <translation>&amp;Of: zo kan het ook zijn</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhyDialog</name>
    <message>
        <source>Why didn&apos;t it do it?</source>
        <translation>Waarom is het niet gebeurd?</translation>
    </message>
    <message>
        <source>&amp;Behaviour:</source>
        <translation>&amp;Taak:</translation>
    </message>
    <message>
        <source>&amp;At:</source>
        <translation>&amp;Om:</translation>
    </message>
    <message>
        <source>What it waits for, as it was then:</source>
        <translation>Waar het op wacht, zoals het toen was:</translation>
    </message>
    <message>
        <source>Its conditions, met or not</source>
        <translation>De voorwaarden, vervuld of niet</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Sluiten</translation>
    </message>
    <message>
        <source>I have not been taught anything yet, so there is nothing to explain.</source>
        <translation>Mij is nog niets geleerd, dus er valt niets uit te leggen.</translation>
    </message>
    <message>
        <source>✓ yes: %1</source>
        <translation>✓ ja: %1</translation>
    </message>
    <message>
        <source>✗ no: %1</source>
        <translation>✗ nee: %1</translation>
    </message>
    <message>
        <source>met: %1</source>
        <translation>vervuld: %1</translation>
    </message>
    <message>
        <source>not met: %1</source>
        <translation>niet vervuld: %1</translation>
    </message>
    <message>
        <source>It waits for nothing: it may run at any time.</source>
        <translation>Het wacht nergens op: het kan op elk moment lopen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::style</name>
    <message>
        <source> minute</source>
        <translation> minuut</translation>
    </message>
    <message>
        <source> minutes</source>
        <translation> minuten</translation>
    </message>
</context>
</TS>
