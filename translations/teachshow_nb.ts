<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="nb_NO">
<context>
    <name>QLineEdit</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Angre</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Gjør om</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>&amp;Klipp ut</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>K&amp;opier</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>&amp;Lim inn</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Slett</translation>
    </message>
    <message>
        <source>Select All</source>
        <translation>Merk alt</translation>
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
        <translation>Avbryt</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Lukk</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Ja</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Nei</translation>
    </message>
</context>
<context>
    <name>QTabBar</name>
    <message>
        <source>Scroll Left</source>
        <translation>Rull til venstre</translation>
    </message>
    <message>
        <source>Scroll Right</source>
        <translation>Rull til høyre</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>Commit</source>
        <translation>Bekreft</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Hjelp</translation>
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
        <translation>Programmet kunne ikke starte:

%1</translation>
    </message>
    <message>
        <source>This database is in use by another program: %1 (process %2) on %3, since %4.</source>
        <translation>Denne databasen er i bruk av et annet program: %1 (prosess %2) på %3, siden %4.</translation>
    </message>
    <message>
        <source>You can look at it read-only: nothing is saved and the house does not run.</source>
        <translation>Du kan se på den skrivebeskyttet: ingenting lagres, og huset kjører ikke.</translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation>&amp;Åpne skrivebeskyttet</translation>
    </message>
    <message>
        <source>This database belongs to the house &quot;%1&quot;; replace it with &quot;%2&quot;?</source>
        <translation>Denne databasen tilhører huset «%1»; erstatte det med «%2»?</translation>
    </message>
    <message>
        <source>A backup copy of the database is written first. Sensors the new house lacks keep their history but are no longer shown.</source>
        <translation>Først skrives en sikkerhetskopi av databasen. Sensorer det nye huset ikke har, beholder historikken sin, men vises ikke lenger.</translation>
    </message>
    <message>
        <source>&amp;Replace the house</source>
        <translation>&amp;Erstatt huset</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Avslutt</translation>
    </message>
    <message>
        <source>This database is in use by another program.</source>
        <translation>Denne databasen brukes av et annet program.</translation>
    </message>
</context>
<context>
    <name>ts::Actions</name>
    <message>
        <source>send %1 to %2</source>
        <translation>sende %1 til %2</translation>
    </message>
    <message>
        <source>there is no outbox to send messages from</source>
        <translation>det finnes ingen utboks å sende meldinger fra</translation>
    </message>
    <message>
        <source>go into the %1</source>
        <translation>gå inn i %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>gå til %1</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1</source>
        <translation>roboten kan ikke gå til %1</translation>
    </message>
    <message>
        <source>go to where I am</source>
        <translation>gå dit jeg er</translation>
    </message>
    <message>
        <source>raise the tray</source>
        <translation>heve brettet</translation>
    </message>
    <message>
        <source>lower the tray</source>
        <translation>senke brettet</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>si %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>count one more in %1</source>
        <translation>telle én til i %1</translation>
    </message>
    <message>
        <source>remember that %1 is %2</source>
        <translation>huske at %1 er %2</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>sette %1 til %2</translation>
    </message>
    <message>
        <source>there is no sensor %1 any more</source>
        <translation>sensoren %1 finnes ikke lenger</translation>
    </message>
    <message>
        <source>wait %1</source>
        <translation>vente %1</translation>
    </message>
    <message>
        <source>not sent again: the same message went to %1 at %2</source>
        <translation>ikke sendt igjen: den samme meldingen gikk til %1 klokken %2</translation>
    </message>
    <message>
        <source>white</source>
        <translation>hvit</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>gul</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rød</translation>
    </message>
    <message>
        <source>green</source>
        <translation>grønn</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>blå</translation>
    </message>
    <message>
        <source>turn the light off</source>
        <translation>slå av lyset</translation>
    </message>
    <message>
        <source>turn the light %1</source>
        <translation>gjøre lyset %1</translation>
    </message>
    <message>
        <source>nod</source>
        <translation>nikke</translation>
    </message>
    <message>
        <source>look down</source>
        <translation>se ned</translation>
    </message>
    <message>
        <source>lean back</source>
        <translation>lene seg bakover</translation>
    </message>
    <message>
        <source>shake the torso</source>
        <translation>riste overkroppen</translation>
    </message>
    <message>
        <source>stand up straight</source>
        <translation>stå rett opp</translation>
    </message>
    <message>
        <source>ask %1 on the screen (%2)</source>
        <translation>spørre %1 på skjermen (%2)</translation>
    </message>
    <message>
        <source>the last step did not work (%1)</source>
        <translation>det siste steget virket ikke (%1)</translation>
    </message>
    <message>
        <source>the house changed</source>
        <translation>huset endret seg</translation>
    </message>
    <message>
        <source>the house kept changing while I tried</source>
        <translation>huset fortsatte å endre seg mens jeg prøvde</translation>
    </message>
    <message>
        <source>nothing to do</source>
        <translation>ingenting å gjøre</translation>
    </message>
    <message>
        <source>plan again to %1 (%2): %3</source>
        <translation>planlegge på nytt for å %1 (%2): %3</translation>
    </message>
    <message>
        <source>plan to %1: %2</source>
        <translation>plan for å %1: %2</translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>fordi %1</translation>
    </message>
    <message>
        <source>bring me the %1</source>
        <translation>hente %1 til meg</translation>
    </message>
    <message>
        <source>take the %1 to the %2</source>
        <translation>ta %1 til %2</translation>
    </message>
    <message>
        <source>carry the %1 to the %2</source>
        <translation>bære %1 til %2</translation>
    </message>
    <message>
        <source>clear the %1 (things go to the %2)</source>
        <translation>rydde %1 (tingene går til %2)</translation>
    </message>
    <message>
        <source>the plans for fetching and carrying could not be read: %1</source>
        <translation>planene for å hente og bære kunne ikke leses: %1</translation>
    </message>
    <message>
        <source>this house has no such object</source>
        <translation>dette huset har ingen slik gjenstand</translation>
    </message>
    <message>
        <source>basic</source>
        <translation>nøytralt</translation>
    </message>
    <message>
        <source>happy</source>
        <translation>glad</translation>
    </message>
    <message>
        <source>sad</source>
        <translation>trist</translation>
    </message>
    <message>
        <source>surprised</source>
        <translation>overrasket</translation>
    </message>
    <message>
        <source>show a %1 face</source>
        <translation>vise et %1 ansikt</translation>
    </message>
    <message>
        <source>offer %1 on the screen</source>
        <translation>tilby %1 på skjermen</translation>
    </message>
    <message>
        <source>take %1 off the screen</source>
        <translation>ta %1 bort fra skjermen</translation>
    </message>
    <message>
        <source>I do not know how to %1</source>
        <translation>jeg vet ikke hvordan jeg skal %1</translation>
    </message>
    <message>
        <source>I could not work out how to %1: the plan would be too long</source>
        <translation>jeg fant ikke ut hvordan jeg skal %1: planen ville bli for lang</translation>
    </message>
    <message>
        <source>there is no way I can %1 now</source>
        <translation>det er ingen måte jeg kan %1 nå</translation>
    </message>
    <message>
        <source>pick up the %1 onto the tray</source>
        <translation>sette %1 på brettet</translation>
    </message>
    <message>
        <source>put the %1 down here</source>
        <translation>sette %1 fra seg her</translation>
    </message>
    <message>
        <source>offer the %1 on the tray</source>
        <translation>tilby %1 på brettet</translation>
    </message>
    <message>
        <source>ask for the %1 to be put on the tray</source>
        <translation>be om at %1 settes på brettet</translation>
    </message>
    <message>
        <source>my tray</source>
        <translation>brettet mitt</translation>
    </message>
    <message>
        <source>you</source>
        <translation>deg</translation>
    </message>
    <message>
        <source>I cannot fetch or carry anything: %1</source>
        <translation>Jeg kan ikke hente eller bære noe: %1</translation>
    </message>
    <message>
        <source>A planning file was left out: %1</source>
        <translation>En planleggingsfil ble utelatt: %1</translation>
    </message>
</context>
<context>
    <name>ts::Behaviours</name>
    <message>
        <source>there is no room for another taught sensor (ids %1 to %2 are all used)</source>
        <translation>det er ikke plass til flere lærte sensorer (numrene %1 til %2 er alle i bruk)</translation>
    </message>
    <message>
        <source>the behaviour needs a name</source>
        <translation>oppgaven trenger et navn</translation>
    </message>
    <message>
        <source>there is no step for the robot to do</source>
        <translation>det er ikke noe steg for roboten å gjøre</translation>
    </message>
    <message>
        <source>the priority must be between 0 and 1000</source>
        <translation>prioriteten må være mellom 0 og 1000</translation>
    </message>
    <message>
        <source>there are no words to say</source>
        <translation>det er ingen ord å si</translation>
    </message>
    <message>
        <source>the place %1 is not in this house</source>
        <translation>stedet %1 finnes ikke i dette huset</translation>
    </message>
    <message>
        <source>there is no skill called %1</source>
        <translation>det finnes ingen ferdighet som heter %1</translation>
    </message>
    <message>
        <source>there is no behaviour %1</source>
        <translation>oppgaven %1 finnes ikke</translation>
    </message>
    <message>
        <source>there is already a behaviour called %1</source>
        <translation>det finnes allerede en oppgave som heter %1</translation>
    </message>
    <message>
        <source>the behaviour could not be renamed to %1: %2</source>
        <translation>oppgaven kunne ikke få det nye navnet %1: %2</translation>
    </message>
    <message>
        <source>the behaviour %1 cannot be used: %2</source>
        <translation>oppgaven %1 kan ikke brukes: %2</translation>
    </message>
    <message>
        <source>a behaviour needs a name</source>
        <translation>en oppgave trenger et navn</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be saved: %2</source>
        <translation>oppgaven %1 kunne ikke lagres: %2</translation>
    </message>
    <message>
        <source>the action</source>
        <translation>handlingen</translation>
    </message>
    <message>
        <source>could not %1</source>
        <translation>kunne ikke %1</translation>
    </message>
    <message>
        <source>could not %1: %2</source>
        <translation>kunne ikke %1: %2</translation>
    </message>
    <message>
        <source>part of %1</source>
        <translation>del av %1</translation>
    </message>
    <message>
        <source>skills run each other too deeply (at %1)</source>
        <translation>ferdighetene kjører hverandre i for mange ledd (ved %1)</translation>
    </message>
    <message>
        <source>skip %1</source>
        <translation>hoppe over %1</translation>
    </message>
    <message>
        <source>%1 does not hold</source>
        <translation>dette stemmer ikke: %1</translation>
    </message>
    <message>
        <source>the message to %1 could not be kept: %2</source>
        <translation>meldingen til %1 kunne ikke tas vare på: %2</translation>
    </message>
    <message>
        <source>it was changed, disabled or deleted</source>
        <translation>den ble endret, slått av eller slettet</translation>
    </message>
    <message>
        <source>%1 no longer holds</source>
        <translation>dette stemmer ikke lenger: %1</translation>
    </message>
    <message>
        <source>%1 (priority %2) has a higher priority</source>
        <translation>%1 (prioritet %2) har høyere prioritet</translation>
    </message>
    <message>
        <source>all its actions are done</source>
        <translation>alle handlingene er gjort</translation>
    </message>
    <message>
        <source>it will try again after %1, at %2 at the earliest</source>
        <translation>den prøver igjen om %1, tidligst kl. %2</translation>
    </message>
    <message>
        <source>the skill needs a name</source>
        <translation>ferdigheten trenger et navn</translation>
    </message>
    <message>
        <source>there is no step in the skill %1</source>
        <translation>ferdigheten %1 har ingen steg</translation>
    </message>
    <message>
        <source> runs </source>
        <translation> kjører </translation>
    </message>
    <message>
        <source>, which runs </source>
        <translation>, som kjører </translation>
    </message>
    <message>
        <source>the skill would run itself for ever: %1</source>
        <translation>ferdigheten ville kjørt seg selv i det uendelige: %1</translation>
    </message>
    <message>
        <source>the skill %1 is used by %2</source>
        <translation>ferdigheten %1 brukes av %2</translation>
    </message>
    <message>
        <source>Lowers the tray when nothing is on it.</source>
        <translation>Senker brettet når det ikke ligger noe på det.</translation>
    </message>
    <message>
        <source>Goes to the person and lowers the tray if it is empty.</source>
        <translation>Går til personen og senker brettet hvis det er tomt.</translation>
    </message>
    <message>
        <source>Goes to the place %1.</source>
        <translation>Går til stedet %1.</translation>
    </message>
    <message>
        <source>there is no time for the reminder</source>
        <translation>påminnelsen har ikke noe klokkeslett</translation>
    </message>
    <message>
        <source>the time of the reminder is not a time of day</source>
        <translation>tiden for påminnelsen er ikke et klokkeslett</translation>
    </message>
    <message>
        <source>a reminder cannot be at midnight itself: choose 00:01 or later</source>
        <translation>en påminnelse kan ikke være nøyaktig ved midnatt: velg 00:01 eller senere</translation>
    </message>
    <message>
        <source>there are no words for the robot to say</source>
        <translation>det er ingen ord for roboten å si</translation>
    </message>
    <message>
        <source>the robot can say it again after at most 12 hours</source>
        <translation>roboten kan si det igjen etter høyst 12 timer</translation>
    </message>
    <message>
        <source>Every day</source>
        <translation>Hver dag</translation>
    </message>
    <message>
        <source>On %1</source>
        <translation>På %1</translation>
    </message>
    <message>
        <source>(no time)</source>
        <translation>(uten klokkeslett)</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>si %1</translation>
    </message>
    <message>
        <source>%1 at %2: %3.</source>
        <translation>%1 kl. %2: %3.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> og </translation>
    </message>
    <message>
        <source>If I have not answered, say it again after %1.</source>
        <translation>Hvis jeg ikke har svart, si det igjen etter %1.</translation>
    </message>
    <message>
        <source>Re-arms %1 for its next day.</source>
        <translation>Gjør %1 klar til neste dag.</translation>
    </message>
    <message>
        <source>Says %1 again when it was not answered.</source>
        <translation>Sier %1 igjen når det ikke ble svart.</translation>
    </message>
    <message>
        <source>there is no event to react to</source>
        <translation>det er ingen hendelse å reagere på</translation>
    </message>
    <message>
        <source>(no event)</source>
        <translation>(ingen hendelse)</translation>
    </message>
    <message>
        <source> while </source>
        <translation> mens </translation>
    </message>
    <message>
        <source>Whenever %1: %2.</source>
        <translation>Hver gang %1: %2.</translation>
    </message>
    <message>
        <source>Once each time it happens.</source>
        <translation>Én gang hver gang det skjer.</translation>
    </message>
    <message>
        <source>there is no condition saying when</source>
        <translation>det er ikke noe vilkår som sier når</translation>
    </message>
    <message>
        <source>If %1: %2.</source>
        <translation>Hvis %1: %2.</translation>
    </message>
    <message>
        <source>Once each time this becomes true.</source>
        <translation>Én gang hver gang dette blir sant.</translation>
    </message>
    <message>
        <source>Re-arms %1 once it is over.</source>
        <translation>Gjør %1 klar igjen når det er over.</translation>
    </message>
    <message>
        <source>Notices each time it happens, for %1.</source>
        <translation>Merker hver gang det skjer, for %1.</translation>
    </message>
    <message>
        <source>Repeats %1 every %2.</source>
        <translation>Gjentar %1 hver gang det har gått %2.</translation>
    </message>
    <message>
        <source>there is no condition saying what must last</source>
        <translation>det er ikke noe vilkår som sier hva som må vare</translation>
    </message>
    <message>
        <source>how long it must last is missing</source>
        <translation>det mangler hvor lenge det må vare</translation>
    </message>
    <message>
        <source>how often to repeat cannot be negative</source>
        <translation>hvor ofte det skal gjentas, kan ikke være negativt</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 i mer enn %2</translation>
    </message>
    <message>
        <source>, and </source>
        <translation>, og </translation>
    </message>
    <message>
        <source>When %1: %2.</source>
        <translation>Når %1: %2.</translation>
    </message>
    <message>
        <source>Again every %1 while it is still so.</source>
        <translation>Igjen hver gang det har gått %1, så lenge det fortsatt er slik.</translation>
    </message>
    <message>
        <source>Once each time.</source>
        <translation>Én gang hver gang.</translation>
    </message>
    <message>
        <source>there is no condition saying when to start reminding</source>
        <translation>det er ikke noe vilkår som sier når påminnelsene skal begynne</translation>
    </message>
    <message>
        <source>there is no condition saying when to stop reminding</source>
        <translation>det er ikke noe vilkår som sier når påminnelsene skal slutte</translation>
    </message>
    <message>
        <source>how often to remind is missing</source>
        <translation>det mangler hvor ofte påminnelsen skal gjentas</translation>
    </message>
    <message>
        <source>Again every %1 until %2.</source>
        <translation>Igjen hver gang det har gått %1, til %2.</translation>
    </message>
    <message>
        <source>I do not remember the house as far back as %1.</source>
        <translation>Jeg husker ikke huset så langt tilbake som %1.</translation>
    </message>
    <message>
        <source>%1 has not come yet: choose a time before now (%2).</source>
        <translation>%1 har ikke kommet ennå: velg et tidspunkt før nå (%2).</translation>
    </message>
    <message>
        <source>it had not done it yet for this occasion</source>
        <translation>den hadde ikke gjort det ennå denne gangen</translation>
    </message>
    <message>
        <source>it had already done it for this occasion (it does it again once the occasion is over)</source>
        <translation>den hadde allerede gjort det denne gangen (den gjør det igjen når det er over)</translation>
    </message>
    <message>
        <source>it had already done it for this occasion</source>
        <translation>den hadde allerede gjort det denne gangen</translation>
    </message>
    <message>
        <source>At %1 everything it waits for was true, so it could run.</source>
        <translation>Klokken %1 var alt den venter på oppfylt, så den kunne kjøre.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>At %1 it did not run because: %2.</source>
        <translation>Klokken %1 kjørte den ikke fordi: %2.</translation>
    </message>
    <message>
        <source>At %1 you had not taught me %2 yet.</source>
        <translation>Klokken %1 hadde du ikke lært meg %2 ennå.</translation>
    </message>
    <message>
        <source>%1 has no behaviour of its own to look at.</source>
        <translation>%1 har ingen egen atferd å se på.</translation>
    </message>
    <message>
        <source>it was not so that %1</source>
        <translation>dette stemte ikke: %1</translation>
    </message>
    <message>
        <source>there is no file name to save to</source>
        <translation>det er ikke noe filnavn å lagre til</translation>
    </message>
    <message>
        <source>“%1” could not be written (%2). Choose a folder you may write to.</source>
        <translation>«%1» kunne ikke skrives (%2). Velg en mappe du kan skrive i.</translation>
    </message>
    <message>
        <source>“%1” could not be written completely (%2); nothing was changed.</source>
        <translation>«%1» kunne ikke skrives helt (%2); ingenting ble endret.</translation>
    </message>
    <message>
        <source>the behaviour&apos;s name</source>
        <translation>navnet på oppgaven</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1: it is not a place the robot may stand</source>
        <translation>roboten kan ikke gå til %1: det er ikke et sted roboten kan stå</translation>
    </message>
    <message>
        <source>the skill&apos;s name</source>
        <translation>navnet på ferdigheten</translation>
    </message>
    <message>
        <source>the days of the reminder must be from Monday to Sunday</source>
        <translation>dagene for påminnelsen må være fra mandag til søndag</translation>
    </message>
    <message>
        <source>how long it must last can be at most a year</source>
        <translation>hvor lenge det må vare, kan være høyst ett år</translation>
    </message>
    <message>
        <source>how often to repeat can be at most once a year</source>
        <translation>det kan gå høyst ett år mellom hver gjentakelse</translation>
    </message>
    <message>
        <source>how often to remind can be at most once a year</source>
        <translation>det kan gå høyst ett år mellom hver påminnelse</translation>
    </message>
    <message>
        <source>%1 is empty: please type a few words</source>
        <translation>%1 er tomt: skriv noen få ord</translation>
    </message>
    <message>
        <source>%1 is too long (%2 letters): please use at most %3</source>
        <translation>%1 er for langt (%2 tegn): bruk høyst %3</translation>
    </message>
    <message>
        <source>%1 has a character that cannot be shown (such as a NUL or a control character): please type it again</source>
        <translation>%1 har et tegn som ikke kan vises (for eksempel NUL eller et kontrolltegn): skriv det på nytt</translation>
    </message>
    <message>
        <source>the words to say are too long (%1 letters): please use at most %2</source>
        <translation>ordene som skal sies, er for lange (%1 tegn): bruk høyst %2</translation>
    </message>
    <message>
        <source>the words to say have a character that cannot be said (such as a NUL or a control character): please type them again</source>
        <translation>ordene som skal sies, har et tegn som ikke kan sies (for eksempel NUL eller et kontrolltegn): skriv dem på nytt</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its conditions is missing</source>
        <translation>oppgaven %1 kunne ikke lages: en av betingelsene mangler</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its steps is missing</source>
        <translation>oppgaven %1 kunne ikke lages: et av trinnene mangler</translation>
    </message>
    <message>
        <source>skills may run other skills at most %1 deep, but %2 … goes %3 deep</source>
        <translation>ferdigheter kan kjøre andre ferdigheter høyst %1 nivåer dypt, men %2 … går %3 nivåer dypt</translation>
    </message>
    <message>
        <source>there are two skills called %1</source>
        <translation>det finnes to ferdigheter som heter %1</translation>
    </message>
    <message>
        <source>%1 has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type it again</source>
        <translation>%1 har et usynlig tegn eller et som snur skriften (som et mellomrom uten bredde eller en høyre-til-venstre-overstyring): skriv det inn på nytt</translation>
    </message>
    <message>
        <source>the words to say have an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type them again</source>
        <translation>ordene som skal sies, har et usynlig tegn eller et som snur skriften (som et mellomrom uten bredde eller en høyre-til-venstre-overstyring): skriv dem inn på nytt</translation>
    </message>
    <message>
        <source>“%1” is being tested</source>
        <translation>«%1» blir testet</translation>
    </message>
    <message>
        <source>the sensor %1</source>
        <translation>sensoren %1</translation>
    </message>
    <message>
        <source>the place %1</source>
        <translation>stedet %1</translation>
    </message>
    <message>
        <source>the room %1</source>
        <translation>rommet %1</translation>
    </message>
    <message>
        <source>the skill %1</source>
        <translation>ferdigheten %1</translation>
    </message>
    <message>
        <source>%1 (used by %2)</source>
        <translation>%1 (brukt av %2)</translation>
    </message>
    <message>
        <source>it failed</source>
        <translation>det mislyktes</translation>
    </message>
    <message>
        <source>OK, I&apos;ve done it</source>
        <translation>OK, jeg har gjort det</translation>
    </message>
    <message>
        <source>Not now</source>
        <translation>Ikke nå</translation>
    </message>
    <message>
        <source>Does not say %1 again: it was answered “%2”.</source>
        <translation>Sier ikke %1 igjen: svaret var «%2».</translation>
    </message>
    <message>
        <source>Notes the answer “%1” to %2: it is said again as taught.</source>
        <translation>Noterer svaret «%1» på %2: det blir sagt igjen slik det ble lært.</translation>
    </message>
</context>
<context>
    <name>ts::Conditions</name>
    <message>
        <source>“%1”</source>
        <comment>quotation marks around a name or words</comment>
        <translation>«%1»</translation>
    </message>
    <message>
        <source>%1 has been %2 for more than %3</source>
        <translation>%1 har vært %2 i mer enn %3</translation>
    </message>
    <message>
        <source>either %1</source>
        <translation>enten %1</translation>
    </message>
    <message>
        <source>, or </source>
        <translation>, eller </translation>
    </message>
    <message>
        <source>%1 is not %2</source>
        <translation>%1 er ikke %2</translation>
    </message>
    <message>
        <source>it is not so that %1</source>
        <translation>det er ikke slik at %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>not %1</source>
        <translation>ikke %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>over %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>under %1</translation>
    </message>
    <message>
        <source>%1 is %2</source>
        <translation>%1 er %2</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>personen</translation>
    </message>
    <message>
        <source>not </source>
        <translation>ikke </translation>
    </message>
    <message>
        <source>the morning</source>
        <translation>morgen</translation>
    </message>
    <message>
        <source>the afternoon</source>
        <translation>ettermiddag</translation>
    </message>
    <message>
        <source>the evening</source>
        <translation>kveld</translation>
    </message>
    <message>
        <source>night</source>
        <translation>natt</translation>
    </message>
    <message>
        <source>it is %1</source>
        <translation>det er %1</translation>
    </message>
    <message>
        <source>it is after %1</source>
        <translation>det er etter kl. %1</translation>
    </message>
    <message>
        <source>it is before %1</source>
        <translation>det er før kl. %1</translation>
    </message>
    <message>
        <source>it is between %1 and %2</source>
        <translation>det er mellom kl. %1 og %2</translation>
    </message>
    <message>
        <source>it is %1 (%2 to %3)</source>
        <translation>det er %1 (%2 til %3)</translation>
    </message>
    <message>
        <source>it is a %1</source>
        <translation>det er %1</translation>
    </message>
    <message>
        <source>it is a %1 or %2</source>
        <translation>det er %1 eller %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>it is any day from %1</source>
        <translation>det er en hvilken som helst dag fra og med %1</translation>
    </message>
    <message>
        <source>it is one of every %1 days, counting from %2</source>
        <translation>det er hver %1. dag, regnet fra %2</translation>
    </message>
    <message>
        <source>the robot</source>
        <translation>roboten</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>i %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>ved %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray</source>
        <translation>robotens brett</translation>
    </message>
    <message>
        <source>raised</source>
        <comment>the tray</comment>
        <translation>hevet</translation>
    </message>
    <message>
        <source>lowered</source>
        <comment>the tray</comment>
        <translation>senket</translation>
    </message>
    <message>
        <source>full</source>
        <comment>the tray</comment>
        <translation>fullt</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>the tray</comment>
        <translation>tomt</translation>
    </message>
    <message>
        <source>%1 was %2 within the last %3</source>
        <translation>%1 var %2 for mindre enn %3 siden</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>ingen steder</translation>
    </message>
    <message>
        <source>on the tray</source>
        <translation>på brettet</translation>
    </message>
    <message>
        <source>with the person</source>
        <translation>hos personen</translation>
    </message>
</context>
<context>
    <name>ts::Learning</name>
    <message>
        <source>The saved model is damaged: its sensors do not match its rules.</source>
        <translation>Den lagrede modellen er skadet: sensorene passer ikke med reglene.</translation>
    </message>
    <message>
        <source>That activity no longer exists.</source>
        <translation>Den aktiviteten finnes ikke lenger.</translation>
    </message>
    <message>
        <source>Nothing has been recorded yet. Please show me &quot;%1&quot; first.</source>
        <translation>Ingenting er tatt opp ennå. Vis meg «%1» først.</translation>
    </message>
    <message>
        <source>There is no recording of &quot;%1&quot; yet. Please show it to me first.</source>
        <translation>Det finnes ikke noe opptak av «%1» ennå. Vis meg det først.</translation>
    </message>
    <message>
        <source>Everything recorded so far is &quot;%1&quot;, so there is nothing to tell it apart from. Please also record what you are NOT doing, or another activity.</source>
        <translation>Alt som er tatt opp så langt, er «%1», så det er ingenting å skille det fra. Ta også opp det du IKKE gjør, eller en annen aktivitet.</translation>
    </message>
    <message>
        <source>This activity has not been learnt yet.</source>
        <translation>Denne aktiviteten er ikke lært ennå.</translation>
    </message>
    <message>
        <source>The saved model is damaged and cannot be read; please train it again.</source>
        <translation>Den lagrede modellen er skadet og kan ikke leses; trykk på «Lær det» igjen.</translation>
    </message>
    <message>
        <source>Please give the activity a name, such as &quot;Preparing food&quot;.</source>
        <translation>Gi aktiviteten et navn, for eksempel «Lager mat».</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot;. Please choose another name.</source>
        <translation>Det finnes allerede en aktivitet som heter «%1». Velg et annet navn.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is already the name of a sensor. Please choose another name.</source>
        <translation>«%1» er allerede navnet på en sensor. Velg et annet navn.</translation>
    </message>
    <message>
        <source>The activity to put &quot;%1&quot; inside no longer exists.</source>
        <translation>Aktiviteten som «%1» skulle ligge inne i, finnes ikke lenger.</translation>
    </message>
    <message>
        <source>Activities can be nested only three levels deep; &quot;%1&quot; would be a fourth level.</source>
        <translation>Aktiviteter kan bare ligge inne i hverandre i tre nivåer; «%1» ville blitt et fjerde nivå.</translation>
    </message>
    <message>
        <source>There is no room for another activity; please delete one you no longer need.</source>
        <translation>Det er ikke plass til flere aktiviteter; slett en du ikke trenger lenger.</translation>
    </message>
    <message>
        <source>A recording is already running; finish it first.</source>
        <translation>Et opptak pågår allerede; gjør det ferdig først.</translation>
    </message>
    <message>
        <source>What I am not doing</source>
        <translation>Det jeg ikke gjør</translation>
    </message>
    <message>
        <source>Start showing me the main activity first.</source>
        <translation>Begynn først å vise meg hovedaktiviteten.</translation>
    </message>
    <message>
        <source>A recording of what you are not doing cannot have a sub-activity.</source>
        <translation>Et opptak av det du ikke gjør, kan ikke ha en aktivitet inne i seg.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot; that is not part of &quot;%2&quot;. Please choose another name.</source>
        <translation>Det finnes allerede en aktivitet som heter «%1», og den er ikke en del av «%2». Velg et annet navn.</translation>
    </message>
    <message>
        <source>Nothing is being recorded.</source>
        <translation>Ingenting blir tatt opp.</translation>
    </message>
    <message>
        <source>Nothing was recorded: the recording ended before any moment was stored. Please start again and carry on for a little while.</source>
        <translation>Ingenting ble tatt opp: opptaket sluttet før noe øyeblikk ble lagret. Begynn på nytt og hold på en liten stund.</translation>
    </message>
    <message>
        <source>Please give the recording a name.</source>
        <translation>Gi opptaket et navn.</translation>
    </message>
    <message>
        <source>That recording no longer exists.</source>
        <translation>Det opptaket finnes ikke lenger.</translation>
    </message>
    <message>
        <source>This recording is still running; finish it first.</source>
        <translation>Dette opptaket pågår fortsatt; gjør det ferdig først.</translation>
    </message>
    <message>
        <source>ALWAYS %1 [%2%]</source>
        <comment>a rule without conditions</comment>
        <translation>ALLTID %1 [%2 %]</translation>
    </message>
    <message>
        <source>IF %1 THEN %2 [%3%]</source>
        <comment>a learnt rule</comment>
        <translation>HVIS %1 SÅ %2 [%3 %]</translation>
    </message>
    <message>
        <source> AND </source>
        <comment>between the conditions of a rule</comment>
        <translation> OG </translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Det navnet er for langt (%1 tegn). Bruk noen få ord, høyst %2 tegn.</translation>
    </message>
    <message>
        <source>That name has a character that cannot be shown (such as a NUL or a control character). Please type it again.</source>
        <translation>Det navnet har et tegn som ikke kan vises (for eksempel NUL eller et kontrolltegn). Skriv det på nytt.</translation>
    </message>
    <message>
        <source>That name has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override). Please type it again.</source>
        <translation>Det navnet har et usynlig tegn eller et som snur skriften (som et mellomrom uten bredde eller en høyre-til-venstre-overstyring). Skriv det inn på nytt.</translation>
    </message>
    <message>
        <source>not %1</source>
        <comment>the other class of an activity&apos;s model: not that activity</comment>
        <translation>ikke %1</translation>
    </message>
    <message>
        <source>OTHERWISE %1 [%2%]</source>
        <comment>when no learnt rule fits</comment>
        <translation>ELLERS %1 [%2 %]</translation>
    </message>
    <message>
        <source>The check was stopped.</source>
        <translation>Sjekken ble stoppet.</translation>
    </message>
    <message>
        <source>“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I can check myself on one demonstration while learning from the others.</source>
        <translation>«%1»: Jeg kan ikke si ennå hvor godt jeg kjenner det igjen. Vis meg det én gang til: da kan jeg sjekke meg selv på én demonstrasjon mens jeg lærer av de andre.</translation>
    </message>
    <message>
        <source>I recognised it every time on what you showed me.</source>
        <translation>Jeg kjente det igjen hver gang i det du viste meg.</translation>
    </message>
    <message>
        <source>I did not recognise it on what you showed me. Please show me more of it.</source>
        <translation>Jeg kjente det ikke igjen i det du viste meg. Vis meg mer av det.</translation>
    </message>
    <message>
        <source>I hardly ever recognised it on what you showed me. Please show me more of it.</source>
        <translation>Jeg kjente det nesten aldri igjen i det du viste meg. Vis meg mer av det.</translation>
    </message>
    <message>
        <source>I recognised it nearly every time on what you showed me.</source>
        <translation>Jeg kjente det igjen nesten hver gang i det du viste meg.</translation>
    </message>
    <message>
        <source>I recognised it 1 time in 10 on what you showed me.</source>
        <translation>Jeg kjente det igjen 1 gang av 10 i det du viste meg.</translation>
    </message>
    <message>
        <source>I recognised it %1 times in 10 on what you showed me.</source>
        <translation>Jeg kjente det igjen %1 ganger av 10 i det du viste meg.</translation>
    </message>
    <message>
        <source>I often confuse it with “%1”.</source>
        <translation>Jeg forveksler det ofte med «%1».</translation>
    </message>
    <message>
        <source>I also thought it was happening 1 time in 10 when you were doing something else.</source>
        <translation>Jeg trodde også 1 gang av 10 at det skjedde mens du gjorde noe annet.</translation>
    </message>
    <message>
        <source>I also thought it was happening %1 times in 10 when you were doing something else.</source>
        <translation>Jeg trodde også %1 ganger av 10 at det skjedde mens du gjorde noe annet.</translation>
    </message>
    <message>
        <source>“%1”: %2</source>
        <translation>«%1»: %2</translation>
    </message>
</context>
<context>
    <name>ts::Planning</name>
    <message>
        <source>I was already at the ?destination</source>
        <translation>jeg allerede var ved ?destination</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are beside it</source>
        <translation>armen min ikke kan plukke opp ?object, og du er ved siden av</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are in the room where it is</source>
        <translation>armen min ikke kan plukke opp ?object, og du er i samme rom</translation>
    </message>
    <message>
        <source>my arm cannot put the ?object down, so you take it from my tray at the ?destination</source>
        <translation>armen min ikke kan sette fra seg ?object; du tar ?object fra brettet mitt ved ?destination</translation>
    </message>
    <message>
        <source>my tray was full</source>
        <translation>brettet mitt var fullt</translation>
    </message>
    <message>
        <source>nothing I can pick up is left at the ?surface</source>
        <translation>det ikke er noe igjen ved ?surface som jeg kan plukke opp</translation>
    </message>
    <message>
        <source>the ?object can wait for you at the ?table</source>
        <translation>?object kan vente på deg ved ?table</translation>
    </message>
    <message>
        <source>the ?object goes to the ?destination</source>
        <translation>?object skal til ?destination</translation>
    </message>
    <message>
        <source>the ?object is already at the ?destination</source>
        <translation>?object allerede er ved ?destination</translation>
    </message>
    <message>
        <source>the ?object is to be carried to the ?table on my tray</source>
        <translation>?object skal bæres til ?table på brettet mitt</translation>
    </message>
    <message>
        <source>the ?object was already on my tray</source>
        <translation>?object allerede var på brettet mitt</translation>
    </message>
    <message>
        <source>the ?object was at the ?place</source>
        <translation>?object var ved ?place</translation>
    </message>
    <message>
        <source>the ?object was here at the ?place</source>
        <translation>?object var her ved ?place</translation>
    </message>
    <message>
        <source>the ?object was on my tray</source>
        <translation>?object var på brettet mitt</translation>
    </message>
    <message>
        <source>the ?object was still at the ?surface</source>
        <translation>?object fortsatt var ved ?surface</translation>
    </message>
    <message>
        <source>you already have the ?object</source>
        <translation>du allerede har ?object</translation>
    </message>
    <message>
        <source>you asked for the ?object and you are here</source>
        <translation>du ba om ?object og er her</translation>
    </message>
    <message>
        <source>you asked for the ?object at the ?destination</source>
        <translation>du ba om ?object ved ?destination</translation>
    </message>
    <message>
        <source>you asked for the ?object</source>
        <translation>du ba om ?object</translation>
    </message>
    <message>
        <source>I cannot carry the ?object to the ?table</source>
        <translation>jeg kan ikke bære ?object til ?table</translation>
    </message>
    <message>
        <source>I cannot clear the ?surface</source>
        <translation>jeg kan ikke rydde ?surface</translation>
    </message>
    <message>
        <source>I cannot hand you the ?object</source>
        <translation>jeg kan ikke gi deg ?object</translation>
    </message>
    <message>
        <source>I cannot put the ?object at the ?destination</source>
        <translation>jeg kan ikke sette ?object ved ?destination</translation>
    </message>
    <message>
        <source>I cannot take the ?object to the ?destination</source>
        <translation>jeg kan ikke ta ?object til ?destination</translation>
    </message>
    <message>
        <source>the ?object is not anywhere I can reach</source>
        <translation>?object er ikke noe sted jeg kan nå</translation>
    </message>
</context>
<context>
    <name>ts::Simulation</name>
    <message>
        <source>Sensor %1 is not something that can be switched.</source>
        <translation>Sensor %1 er ikke noe som kan slås på eller av.</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>står</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>går</translation>
    </message>
    <message>
        <source>sitting</source>
        <translation>sitter</translation>
    </message>
    <message>
        <source>lying down</source>
        <translation>ligger</translation>
    </message>
    <message>
        <source>The person cannot get to %1: it is inside a wall or furniture.</source>
        <translation>Personen kommer seg ikke til %1: det er inne i en vegg eller et møbel.</translation>
    </message>
    <message>
        <source>The person cannot get to %1 from where they are.</source>
        <translation>Personen kommer seg ikke til %1 fra der personen er.</translation>
    </message>
    <message>
        <source>A new movement replaced it.</source>
        <translation>En ny bevegelse erstattet den.</translation>
    </message>
    <message>
        <source>A new tray command replaced it.</source>
        <translation>En ny kommando for brettet erstattet den.</translation>
    </message>
    <message>
        <source>The robot started saying something else.</source>
        <translation>Roboten begynte å si noe annet.</translation>
    </message>
    <message>
        <source>There is nothing to say.</source>
        <translation>Det er ingenting å si.</translation>
    </message>
    <message>
        <source>There is no such command.</source>
        <translation>Den kommandoen finnes ikke.</translation>
    </message>
    <message>
        <source>It was cancelled.</source>
        <translation>Den ble avbrutt.</translation>
    </message>
    <message>
        <source>There is no place %1 in this house.</source>
        <translation>Det finnes ikke noe sted %1 i dette huset.</translation>
    </message>
    <message>
        <source>The robot cannot go to “%1”: it is a place for the person only.</source>
        <translation>Roboten kan ikke gå til «%1»: det er et sted bare for personen.</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>personen</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time: the way was blocked.</source>
        <translation>Roboten kom ikke fram til %1 i tide: veien var stengt.</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time.</source>
        <translation>Roboten kom ikke fram til %1 i tide.</translation>
    </message>
    <message>
        <source>it is too close to furniture or a wall for the robot to stand there</source>
        <translation>det er for nær et møbel eller en vegg til at roboten kan stå der</translation>
    </message>
    <message>
        <source>the robot is stuck where it is</source>
        <translation>roboten sitter fast der den er</translation>
    </message>
    <message>
        <source>there is no way there wide enough for the robot</source>
        <translation>det finnes ingen vei dit som er bred nok for roboten</translation>
    </message>
    <message>
        <source>The robot cannot reach %1: %2.</source>
        <translation>Roboten kommer ikke fram til %1: %2.</translation>
    </message>
    <message>
        <source>Speaking</source>
        <translation>Snakker</translation>
    </message>
    <message>
        <source>Waiting for something to do</source>
        <translation>Venter på noe å gjøre</translation>
    </message>
    <message>
        <source>Waiting: the way to %1 is blocked</source>
        <translation>Venter: veien til %1 er stengt</translation>
    </message>
    <message>
        <source>Turning to face the person</source>
        <translation>Snur seg mot personen</translation>
    </message>
    <message>
        <source>Arriving at %1</source>
        <translation>Kommer fram til %1</translation>
    </message>
    <message>
        <source>Coming to the person</source>
        <translation>Kommer til personen</translation>
    </message>
    <message>
        <source>Going to %1</source>
        <translation>Går til %1</translation>
    </message>
    <message>
        <source>There is nothing to switch there.</source>
        <translation>Det er ingenting å slå på eller av der.</translation>
    </message>
    <message>
        <source>This robot cannot ask questions.</source>
        <translation>Denne roboten kan ikke stille spørsmål.</translation>
    </message>
    <message>
        <source>The robot started another movement.</source>
        <translation>Roboten begynte på en annen bevegelse.</translation>
    </message>
    <message>
        <source>The robot asked something else.</source>
        <translation>Roboten spurte om noe annet.</translation>
    </message>
    <message>
        <source>This is not a signal.</source>
        <translation>Dette er ikke et signal.</translation>
    </message>
    <message>
        <source>The robot is not asking anything.</source>
        <translation>Roboten spør ikke om noe.</translation>
    </message>
    <message>
        <source>There is no answer %1: the robot offers %2.</source>
        <translation>Det finnes ikke noe svar %1: roboten tilbyr %2.</translation>
    </message>
    <message>
        <source>This is the real house: I only show its things. Switch the %1 itself.</source>
        <translation>Dette er det ekte huset: jeg bare viser tingene. Slå %1 av eller på selv.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot sit them down.</source>
        <translation>Dette er det ekte huset: personen simuleres ikke, så jeg kan ikke sette dem ned.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot walk them.</source>
        <translation>Dette er det ekte huset: personen simuleres ikke, så jeg kan ikke la dem gå.</translation>
    </message>
    <message>
        <source>it is on my tray</source>
        <translation>den er på brettet mitt</translation>
    </message>
    <message>
        <source>you have it</source>
        <translation>du har den</translation>
    </message>
    <message>
        <source>it is at the %1</source>
        <translation>den er ved %1</translation>
    </message>
    <message>
        <source>nobody knows where it is</source>
        <translation>ingen vet hvor den er</translation>
    </message>
    <message>
        <source>there is no such object in the house</source>
        <translation>det finnes ingen slik gjenstand i huset</translation>
    </message>
    <message>
        <source>my arm cannot pick up the %1</source>
        <translation>armen min kan ikke plukke opp %1</translation>
    </message>
    <message>
        <source>the %1 is not here: %2</source>
        <translation>%1 er ikke her: %2</translation>
    </message>
    <message>
        <source>my tray is full</source>
        <translation>brettet mitt er fullt</translation>
    </message>
    <message>
        <source>the %1 is not on my tray</source>
        <translation>%1 er ikke på brettet mitt</translation>
    </message>
    <message>
        <source>I am not at a place where I can put it down</source>
        <translation>jeg er ikke et sted der jeg kan sette det fra meg</translation>
    </message>
    <message>
        <source>my arm cannot lift the %1 off the tray</source>
        <translation>armen min kan ikke løfte %1 av brettet</translation>
    </message>
    <message>
        <source>Here is the %1.</source>
        <translation>Her er %1.</translation>
    </message>
    <message>
        <source>Please put the %1 on my tray.</source>
        <translation>Vær så snill å sette %1 på brettet mitt.</translation>
    </message>
    <message>
        <source>you did not take the %1</source>
        <translation>du tok ikke %1</translation>
    </message>
    <message>
        <source>nobody put the %1 on my tray</source>
        <translation>ingen satte %1 på brettet mitt</translation>
    </message>
    <message>
        <source>there is no object %1 in the house</source>
        <translation>det finnes ingen gjenstand %1 i huset</translation>
    </message>
    <message>
        <source>you already hold the %1</source>
        <translation>du holder allerede %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray is full</source>
        <translation>robotens brett er fullt</translation>
    </message>
    <message>
        <source>there is no place %1 in the house</source>
        <translation>det finnes ikke noe sted %1 i huset</translation>
    </message>
    <message>
        <source>On my screen:</source>
        <translation>På skjermen min:</translation>
    </message>
    <message>
        <source>%1 is not holding anything.</source>
        <translation>%1 holder ikke noe.</translation>
    </message>
    <message>
        <source>Things can be put down on a table, a worktop, a desk or a shelf.</source>
        <translation>Ting kan settes på et bord, en benk, en pult eller en hylle.</translation>
    </message>
    <message>
        <source>This robot has no arm for objects.</source>
        <translation>Denne roboten har ingen arm for gjenstander.</translation>
    </message>
</context>
<context>
    <name>ts::Skills</name>
    <message>
        <source>come to me</source>
        <translation>komme til meg</translation>
    </message>
    <message>
        <source>lower the tray if it is empty</source>
        <translation>senke brettet hvis det er tomt</translation>
    </message>
</context>
<context>
    <name>ts::Store</name>
    <message>
        <source>removing the oldest pictures of the history</source>
        <translation>fjerne de eldste bildene i historikken</translation>
    </message>
    <message>
        <source>noting whether the message to %1 was delivered</source>
        <translation>notere om meldingen til %1 ble levert</translation>
    </message>
    <message>
        <source>writing the history</source>
        <translation>skrive historikken</translation>
    </message>
    <message>
        <source>removing an activity made for a recording that did not start</source>
        <translation>fjerne en aktivitet laget for et opptak som ikke startet</translation>
    </message>
    <message>
        <source>removing an empty recording</source>
        <translation>fjerne et tomt opptak</translation>
    </message>
    <message>
        <source>removing an activity made for an empty recording</source>
        <translation>fjerne en aktivitet laget for et tomt opptak</translation>
    </message>
    <message>
        <source>recording what the person shows</source>
        <translation>ta opp det personen viser</translation>
    </message>
    <message>
        <source>saving sensor %1</source>
        <translation>lagre sensor %1</translation>
    </message>
    <message>
        <source>loading the behaviours again</source>
        <translation>laste inn atferdene på nytt</translation>
    </message>
    <message>
        <source>saving the house&apos;s time</source>
        <translation>lagre husets tid</translation>
    </message>
    <message>
        <source>recognising the activities</source>
        <translation>gjenkjenne aktivitetene</translation>
    </message>
    <message>
        <source>preparing the database</source>
        <translation>klargjøre databasen</translation>
    </message>
    <message>
        <source>undoing a change that failed</source>
        <translation>angre en endring som mislyktes</translation>
    </message>
    <message>
        <source>thinning the old sensor log</source>
        <translation>tynne ut den gamle sensorloggen</translation>
    </message>
    <message>
        <source>saving the sensor changes that waited for a busy database</source>
        <translation>lagre sensorendringene som ventet på en opptatt database</translation>
    </message>
    <message>
        <source>reading the sensors again after a change was undone</source>
        <translation>lese sensorene på nytt etter at en endring ble angret</translation>
    </message>
    <message>
        <source>switching off the appliances whose time is up</source>
        <translation>slå av apparatene som har gått ut på tid</translation>
    </message>
    <message>
        <source>The house&apos;s places could not be read: %1</source>
        <translation>Husets steder kunne ikke leses: %1</translation>
    </message>
    <message>
        <source>The house&apos;s sensors could not be read: %1</source>
        <translation>Husets sensorer kunne ikke leses: %1</translation>
    </message>
    <message>
        <source>sending sensor %1 to the home&apos;s broker</source>
        <translation>sending av sensor %1 til husets MQTT-server</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is going offline</source>
        <translation>melding til MQTT-serveren om at huset kobler fra</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is online</source>
        <translation>melding til MQTT-serveren om at huset er tilkoblet</translation>
    </message>
    <message>
        <source>telling the robot to stop</source>
        <translation>beskjed til roboten om å stoppe</translation>
    </message>
    <message>
        <source>passing on the robot&apos;s command</source>
        <translation>videresending av robotens kommando</translation>
    </message>
</context>
<context>
    <name>ts::Time</name>
    <message>
        <source>Monday</source>
        <translation>mandag</translation>
    </message>
    <message>
        <source>Tuesday</source>
        <translation>tirsdag</translation>
    </message>
    <message>
        <source>Wednesday</source>
        <translation>onsdag</translation>
    </message>
    <message>
        <source>Thursday</source>
        <translation>torsdag</translation>
    </message>
    <message>
        <source>Friday</source>
        <translation>fredag</translation>
    </message>
    <message>
        <source>Saturday</source>
        <translation>lørdag</translation>
    </message>
    <message>
        <source>Sunday</source>
        <translation>søndag</translation>
    </message>
    <message>
        <source>Mondays</source>
        <translation>mandager</translation>
    </message>
    <message>
        <source>Tuesdays</source>
        <translation>tirsdager</translation>
    </message>
    <message>
        <source>Wednesdays</source>
        <translation>onsdager</translation>
    </message>
    <message>
        <source>Thursdays</source>
        <translation>torsdager</translation>
    </message>
    <message>
        <source>Fridays</source>
        <translation>fredager</translation>
    </message>
    <message>
        <source>Saturdays</source>
        <translation>lørdager</translation>
    </message>
    <message>
        <source>Sundays</source>
        <translation>søndager</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 og %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>1 second</source>
        <translation>1 sekund</translation>
    </message>
    <message>
        <source>%1 seconds</source>
        <translation>%1 sekunder</translation>
    </message>
    <message>
        <source>1 minute</source>
        <translation>1 minutt</translation>
    </message>
    <message>
        <source>%1 minutes</source>
        <translation>%1 minutter</translation>
    </message>
    <message>
        <source>1 hour</source>
        <translation>1 time</translation>
    </message>
    <message>
        <source>%1 hours</source>
        <translation>%1 timer</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 dag</translation>
    </message>
    <message>
        <source>%1 days</source>
        <translation>%1 dager</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>hours and minutes: 2 hours 30 minutes</comment>
        <translation>%1 og %2</translation>
    </message>
    <message>
        <source>This house was last run until %1, later than the start, %2: time has moved backwards, so what happened after %2 is ignored.</source>
        <translation>Dette huset kjørte sist til %1, senere enn starten, %2: tiden har gått bakover, så det som skjedde etter %2, blir ignorert.</translation>
    </message>
</context>
<context>
    <name>ts::Values</name>
    <message>
        <source>On</source>
        <translation>på</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>av</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>åpen</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>lukket</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>opptatt</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>ledig</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>i gang</translation>
    </message>
    <message>
        <source>Flushing</source>
        <translation>i gang</translation>
    </message>
    <message>
        <source>Ringing</source>
        <translation>aktiv</translation>
    </message>
    <message>
        <source>Raised</source>
        <translation>hevet</translation>
    </message>
    <message>
        <source>Lowered</source>
        <translation>senket</translation>
    </message>
    <message>
        <source>Full</source>
        <translation>fullt</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>tomt</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>No</source>
        <translation>nei</translation>
    </message>
    <message>
        <source>True</source>
        <translation>sann</translation>
    </message>
    <message>
        <source>False</source>
        <translation>usann</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourFiles</name>
    <message>
        <source>The behaviours could not be exported: %1</source>
        <translation>Oppgavene kunne ikke eksporteres: %1</translation>
    </message>
    <message>
        <source>The behaviours could not be written to %1: %2</source>
        <translation>Oppgavene kunne ikke skrives til %1: %2</translation>
    </message>
    <message>
        <source>The behaviours were saved in %1.</source>
        <translation>Oppgavene ble lagret i %1.</translation>
    </message>
    <message>
        <source>Nothing was imported: %1</source>
        <translation>Ingenting ble importert: %1</translation>
    </message>
    <message>
        <source>Nothing was imported: this house lacks what these behaviours use:
%1</source>
        <translation>Ingenting ble importert: dette huset mangler det disse oppgavene bruker:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n behaviour(s) and skill(s) from %1.</source>
        <translation>
            <numerusform>Importerte %n oppgave eller ferdighet fra %1.</numerusform>
            <numerusform>Importerte %n oppgaver og ferdigheter fra %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation>På: Jeg gjør dette. Klikk for å slå det av.</translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation>Av: Jeg gjør ikke dette nå. Klikk for å slå det på.</translation>
    </message>
    <message>
        <source>on</source>
        <translation>på</translation>
    </message>
    <message>
        <source>off</source>
        <translation>av</translation>
    </message>
    <message>
        <source>On</source>
        <translation>På</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Navn</translation>
    </message>
    <message>
        <source>What I do</source>
        <translation>Hva jeg gjør</translation>
    </message>
    <message>
        <source>I cannot use this behaviour any more: %1</source>
        <translation>Jeg kan ikke bruke denne oppgaven lenger: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation>Det jeg har lært</translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation>Jeg har ikke lært noe ennå. Trykk på «Lær meg noe nytt» for å begynne.</translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation>&amp;Endre</translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation>Åpne den valgte oppgaven i «Lær meg noe nytt» for å endre den</translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation>P&amp;røv nå</translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation>Jeg gjør den valgte oppgaven nå, i huset, så du kan se på</translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation>Glem &amp;den</translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation>Jeg slutter å gjøre den valgte oppgaven og glemmer den</translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation>Glemme den?</translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation>Skal jeg glemme «%1»? Jeg slutter å gjøre den, og den kan ikke hentes tilbake.</translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation>Jeg har glemt «%1».</translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation>Se på huset: Jeg gjør «%1» nå.</translation>
    </message>
    <message>
        <source>Only when you tell me (s&amp;kills):</source>
        <translation>Bare når du sier det (&amp;ferdigheter):</translation>
    </message>
    <message>
        <source>What I do only when you tell me</source>
        <translation>Det jeg bare gjør når du sier det</translation>
    </message>
    <message>
        <source>D&amp;o it now</source>
        <translation>Gjør det &amp;nå</translation>
    </message>
    <message>
        <source>I do the selected skill now, in the house, so you can watch</source>
        <translation>Jeg gjør den valgte ferdigheten nå, i huset, så du kan se på</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, så </translation>
    </message>
    <message>
        <source>First choose, in the list, what I should do.</source>
        <translation>Velg først i listen hva jeg skal gjøre.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation>eller %1</translation>
    </message>
    <message>
        <source>and %1</source>
        <translation>og %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation>ikke lært ennå</translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation>%1 %: ja, jeg tror du gjør dette</translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation>%1 %: jeg tror ikke du gjør dette</translation>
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
        <translation>Hvor sikker jeg var de siste minuttene</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation>for 1 minutt siden</translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation>for %1 minutter siden</translation>
    </message>
    <message>
        <source>now</source>
        <translation>nå</translation>
    </message>
</context>
<context>
    <name>ts::gui::DiaryPanel</name>
    <message>
        <source>At this time (a reminder)</source>
        <translation>På dette klokkeslettet (en påminnelse)</translation>
    </message>
    <message>
        <source>After this time</source>
        <translation>Etter dette klokkeslettet</translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation>Før dette klokkeslettet</translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation>Mellom to klokkeslett</translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation>Om morgenen</translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation>Om ettermiddagen</translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation>Om kvelden</translation>
    </message>
    <message>
        <source>At night</source>
        <translation>Om natten</translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation>Bare på noen dager</translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation>for eksempel 17.00 eller 9.30</translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation>Skriv et klokkeslett som 17.00, 9.30 eller 12.30</translation>
    </message>
    <message>
        <source>and</source>
        <translation>og</translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation>for eksempel 18.00</translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation>ikke minn igjen</translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation>Hvis du ikke har svart, sier jeg det igjen etter så lang tid</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Nå&amp;r:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>Kl&amp;okkeslett:</translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation>Disse dagene
(ingen avkrysset: hver dag):</translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation>&amp;Minn igjen etter:</translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation>Skriv klokkeslettet, for eksempel 17.00 eller 9.30.</translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation>Klokkeslettet «%1» finnes ikke. Skriv det slik: 17.00, 9.30 eller 12.30.</translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation>De to klokkeslettene er like. Oppgi et klokkeslett å begynne på og et senere å slutte på.</translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation>Kryss av for dagene.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DoingPanel</name>
    <message>
        <source>When I &amp;see you:</source>
        <translation>Nå&amp;r jeg ser deg:</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation>Du har ikke vist meg noe du gjør ennå. Bruk «Vis meg» i hovedvinduet for å vise meg for eksempel hvordan du lager mat; da dukker det opp her.</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>«%1»</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation>Du har ikke vist meg noe du gjør ennå, så jeg kan ikke vente på det.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation>Si: %1</translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation>Ny oppgave</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation>Lær meg minst én ting å gjøre først.</translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation>Si når jeg skal gjøre det, eller velg «Bare når jeg ber om det».</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation>En påminnelse på et klokkeslett kan ikke kombineres med andre vilkår ennå. Fjern de andre vilkårene, eller lær meg dem som en egen oppgave.</translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation>En påminnelse trenger ord å si. Gå tilbake og legg til et «Si noe»-steg.</translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation>I en påminnelse sier jeg ordene til slutt. Gå tilbake og flytt «si»-steget til slutten.</translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation>Vilkår som er bundet sammen med «eller», må ha samme slags tid.</translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation>Bare én tidslengde kan brukes i en oppgave. Gi alle «i mer enn» samme tid.</translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation>Bare én ting kan være «i det øyeblikket det skjer». De andre kan være «så lenge det er slik».</translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation>«I det øyeblikket det skjer» og «i mer enn» kan ikke brukes sammen.</translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation>Denne oppgaven ble skrevet i den tekniske visningen; den kan endres der.</translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation>hver dag kl. %1</translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation>på %1 kl. %2</translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation>, og igjen etter %1 hvis du ikke har svart</translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation>i det øyeblikket %1</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 i mer enn %2</translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation>, og så igjen hver gang det har gått %1, så lenge det varer</translation>
    </message>
    <message>
        <source>It is so already: “%1” waits until it changes and becomes so again. If you mean “while it is so”, choose that.</source>
        <translation>Det er allerede slik: «%1» venter til det endrer seg og blir slik igjen. Mener du «mens det er slik», velg det.</translation>
    </message>
    <message>
        <source>“%1” is always so: it does not change when I do it.</source>
        <translation>«%1» er alltid slik: det endrer ikke når jeg gjør det.</translation>
    </message>
    <message>
        <source>You taught me “%1” twice; once is enough.</source>
        <translation>Du har lært meg «%1» to ganger; én gang er nok.</translation>
    </message>
    <message>
        <source>“%1” and “%2” are both moments: they will almost never happen at the same time, so I would hardly ever do it. Make one of them “while it is so” or “at some time within the last”.</source>
        <translation>«%1» og «%2» er begge øyeblikk: de skjer nesten aldri samtidig, så jeg ville nesten aldri gjøre det. Gjør ett av dem til «mens det er slik» eller «en gang i løpet av de siste».</translation>
    </message>
    <message>
        <source>“%1” lasts only a moment: together with other conditions I would hardly ever find them all so. Choose “the moment it happens” or “at some time within the last”.</source>
        <translation>«%1» varer bare et øyeblikk: sammen med andre betingelser ville jeg nesten aldri finne alle oppfylt. Velg «i det øyeblikket det skjer» eller «en gang i løpet av de siste».</translation>
    </message>
    <message>
        <source>“%1” is either so or not, so this is always true: I would do it all the time.</source>
        <translation>«%1» er enten slik eller ikke, så dette er alltid sant: jeg ville gjort det hele tiden.</translation>
    </message>
    <message>
        <source>“%1” cannot be two things at once, so I would never do it.</source>
        <translation>«%1» kan ikke være to ting samtidig, så jeg ville aldri gjort det.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation>lær et steg</translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation>fjern et steg</translation>
    </message>
    <message>
        <source>move a step</source>
        <translation>flytt et steg</translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation>lær et vilkår</translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation>fjern et vilkår</translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation>bare når jeg blir bedt om det</translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation>ikke bare når jeg blir bedt om det</translation>
    </message>
    <message>
        <source>name it</source>
        <translation>gi navn</translation>
    </message>
    <message>
        <source>change a step</source>
        <translation>endre et steg</translation>
    </message>
    <message>
        <source>change a condition</source>
        <translation>endre en betingelse</translation>
    </message>
</context>
<context>
    <name>ts::gui::FetchDetails</name>
    <message>
        <source>Choose one of the things in the house</source>
        <translation>Velg en av tingene i huset</translation>
    </message>
    <message>
        <source>Choose where in the house it should go</source>
        <translation>Velg hvor i huset den skal</translation>
    </message>
    <message>
        <source>What should I &amp;take?</source>
        <translation>Hva skal jeg &amp;ta med?</translation>
    </message>
    <message>
        <source>&amp;Where should I take it?</source>
        <translation>&amp;Hvor skal jeg ta den?</translation>
    </message>
    <message>
        <source>I put it down there, or hand it over there when my arm cannot.</source>
        <translation>Jeg setter den fra meg der, eller gir den fra meg der når armen min ikke kan.</translation>
    </message>
    <message>
        <source>To which &amp;table?</source>
        <translation>Til hvilket &amp;bord?</translation>
    </message>
    <message>
        <source>I carry it on my tray; what my arm cannot pick up, you put on my tray.</source>
        <translation>Jeg bærer den på brettet mitt; det armen min ikke kan gripe, setter du på brettet mitt.</translation>
    </message>
    <message>
        <source>What should I &amp;bring you?</source>
        <translation>Hva skal jeg &amp;hente til deg?</translation>
    </message>
    <message>
        <source>I look for it where it is at the time, and bring it to wherever you are.</source>
        <translation>Jeg ser etter den der den er da, og tar den med til der du er.</translation>
    </message>
    <message>
        <source>What should I carr&amp;y?</source>
        <translation>Hva s&amp;kal jeg bære?</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation>Begynte på «%1»</translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation>Stoppet «%1»</translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation>Avbrøt «%1» for noe viktigere</translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation>Ble ferdig med «%1»</translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation>Kunne ikke fullføre «%1»: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Når</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Det jeg gjorde</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Hvorfor</translation>
    </message>
    <message>
        <source> and </source>
        <translation> og </translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>fordi %1</translation>
    </message>
    <message>
        <source>all its steps are done</source>
        <translation>alle stegene er gjort</translation>
    </message>
    <message>
        <source>it had done what it was for</source>
        <translation>den hadde gjort det den skulle</translation>
    </message>
    <message>
        <source>At %1 on %2: %3.</source>
        <translation>Klokken %1 %2: %3.</translation>
    </message>
    <message>
        <source>This is “%1”, which you taught me: %2</source>
        <translation>Dette er «%1», som du lærte meg: %2</translation>
    </message>
    <message>
        <source>It went wrong: %1. Then %2.</source>
        <translation>Det gikk galt: %1. Så %2.</translation>
    </message>
    <message>
        <source>It stopped because %1.</source>
        <translation>Den stoppet fordi %1.</translation>
    </message>
    <message>
        <source>I did it because %1.</source>
        <translation>Jeg gjorde det fordi %1.</translation>
    </message>
    <message>
        <source>This step is %1.</source>
        <translation>Dette steget er %1.</translation>
    </message>
    <message>
        <source>you had not answered the reminder yet</source>
        <translation>du hadde ikke svart på påminnelsen ennå</translation>
    </message>
    <message>
        <source>you answered “%1”</source>
        <translation>du svarte «%1»</translation>
    </message>
    <message>
        <source>Stopped repeating “%1”</source>
        <translation>Sluttet å gjenta «%1»</translation>
    </message>
    <message>
        <source>Will repeat “%1” as taught</source>
        <translation>Gjentar «%1» slik det ble lært</translation>
    </message>
    <message>
        <source>Started “%1” again</source>
        <translation>Startet «%1» igjen</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryPanel</name>
    <message>
        <source>Da&amp;y:</source>
        <translation>&amp;Dag:</translation>
    </message>
    <message>
        <source>◀ &amp;Before</source>
        <translation>◀ Fø&amp;r</translation>
    </message>
    <message>
        <source>Show the day before</source>
        <translation>Vis dagen før</translation>
    </message>
    <message>
        <source>The day shown</source>
        <translation>Dagen som vises</translation>
    </message>
    <message>
        <source>&amp;After ▶</source>
        <translation>&amp;Etter ▶</translation>
    </message>
    <message>
        <source>Show the day after</source>
        <translation>Vis dagen etter</translation>
    </message>
    <message>
        <source>T&amp;oday</source>
        <translation>I d&amp;ag</translation>
    </message>
    <message>
        <source>Show today (in the house&apos;s time)</source>
        <translation>Vis i dag (etter husets tid)</translation>
    </message>
    <message>
        <source>Which behaviour to show</source>
        <translation>Hvilken atferd som vises</translation>
    </message>
    <message>
        <source>Show the robot&apos;s helper ste&amp;ps</source>
        <translation>Vis robo&amp;tens hjelpesteg</translation>
    </message>
    <message>
        <source>Also list the small steps a taught behaviour uses to do things once per occasion</source>
        <translation>Vis også de små stegene en lært atferd bruker for å gjøre noe én gang hver gang</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Det jeg gjorde</translation>
    </message>
    <message>
        <source>The house at that moment</source>
        <translation>Huset i det øyeblikket</translation>
    </message>
    <message>
        <source>Why, in full</source>
        <translation>Hvorfor, i sin helhet</translation>
    </message>
    <message>
        <source>Choose a behaviour and a time: I say which of its conditions were not met then</source>
        <translation>Velg en atferd og et tidspunkt: jeg sier hvilke av betingelsene som ikke var oppfylt da</translation>
    </message>
    <message>
        <source>E&amp;xport to CSV…</source>
        <translation>Eks&amp;porter til CSV…</translation>
    </message>
    <message>
        <source>Save the entries listed here as a file a spreadsheet can open</source>
        <translation>Lagre oppføringene her som en fil et regneark kan åpne</translation>
    </message>
    <message>
        <source>All behaviours</source>
        <translation>All atferd</translation>
    </message>
    <message>
        <source>I did nothing on this day that is listed here.</source>
        <translation>Denne dagen gjorde jeg ingenting som vises her.</translation>
    </message>
    <message>
        <source>Choose a line to see the house at that moment and why.</source>
        <translation>Velg en linje for å se huset i det øyeblikket og hvorfor.</translation>
    </message>
    <message>
        <source>No picture was taken for this moment.</source>
        <translation>Det ble ikke tatt noe bilde av dette øyeblikket.</translation>
    </message>
    <message>
        <source>date</source>
        <translation>dato</translation>
    </message>
    <message>
        <source>time</source>
        <translation>klokkeslett</translation>
    </message>
    <message>
        <source>behaviour</source>
        <translation>atferd</translation>
    </message>
    <message>
        <source>event</source>
        <translation>hendelse</translation>
    </message>
    <message>
        <source>what</source>
        <translation>hva</translation>
    </message>
    <message>
        <source>why</source>
        <translation>hvorfor</translation>
    </message>
    <message>
        <source>what-the-robot-did-%1.csv</source>
        <translation>det-roboten-gjorde-%1.csv</translation>
    </message>
    <message>
        <source>Export to CSV</source>
        <translation>Eksporter til CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-filer (*.csv);;Alle filer (*)</translation>
    </message>
    <message>
        <source>Could not export</source>
        <translation>Kunne ikke eksportere</translation>
    </message>
    <message>
        <source>The list was not saved: %1</source>
        <translation>Listen ble ikke lagret: %1</translation>
    </message>
    <message>
        <source>started</source>
        <translation>startet</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>stoppet</translation>
    </message>
    <message>
        <source>broken off</source>
        <translation>avbrutt</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>ferdig</translation>
    </message>
    <message>
        <source>step</source>
        <translation>steg</translation>
    </message>
    <message>
        <source>went wrong</source>
        <translation>gikk galt</translation>
    </message>
    <message>
        <source>Sho&amp;w only:</source>
        <translation>Vis &amp;bare:</translation>
    </message>
    <message>
        <source>Why d&amp;idn&apos;t it do it?…</source>
        <translation>Hvorfor gjorde den det i&amp;kke?…</translation>
    </message>
    <message>
        <source>Saved 1 line to %1.</source>
        <translation>Lagret 1 linje i %1.</translation>
    </message>
    <message>
        <source>Saved %1 lines to %2.</source>
        <translation>Lagret %1 linjer i %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HousePanel</name>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation>Tingen i rommet: en dør, en lampe, TV-en, et sete …</translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation>I r&amp;ommet:</translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation>T&amp;ingen:</translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation>E&amp;r:</translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation>så lenge det er slik</translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation>i det øyeblikket det skjer (én gang hver gang)</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>i mer enn</translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation>en gang i løpet av de siste</translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation>For ting som bare skjer et øyeblikk, som dørklokken</translation>
    </message>
    <message>
        <source>never</source>
        <translation>aldri</translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation>Hvis det fortsatt er slik, gjør jeg det igjen etter så lang tid. «aldri»: bare én gang.</translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation>    og igjen med &amp;mellomrom på</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Hele huset</translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation>Velg tingen i rommet.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation>Huset</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Klikk på stedet i huset.</translation>
    </message>
    <message>
        <source>Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation>Klikk på bildet av en lampe, TV-en eller en dør for å slå den av eller på. Klikk på gulvet for å gå dit, på et sete for å sette deg. Dra deg selv for å flytte deg. Musehjulet zoomer.</translation>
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
        <translation>Det finnes ingen oversettelse til språket «%1».</translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation>Oversettelsen til språket «%1» mangler i dette programmet.</translation>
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
        <translation>Roboten har ikke sagt noe ennå.</translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation>Lær meg noe &amp;nytt</translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation>Lær roboten hva den skal gjøre, og når (Ctrl+N)</translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation>Det jeg har &amp;lært</translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation>Det jeg &amp;gjorde</translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation>&amp;Huset nå</translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation>Roboten sa: «%1» (kl. %2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fil</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Avslutt</translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation>&amp;Opplæring</translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation>Lær meg noe &amp;nytt …</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>V&amp;isning</translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation>&amp;Større tekst</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>&amp;Mindre tekst</translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation>Snakk &amp;høyt</translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation>Roboten sier ordene sine høyt i tillegg til å vise dem i snakkeboblen</translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation>&amp;Tekniske detaljer (for installatører)</translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation>Tekststørrelse %1 %</translation>
    </message>
    <message>
        <source>The house now</source>
        <translation>Huset nå</translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation>Tekniske detaljer: alle oppgavene jeg kjører</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Klikk på stedet i huset.</translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation>Dette gjør jeg fra nå av.</translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation>Lær meg noe nytt</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Språk</translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation>Gjør ferdig eller avbryt «Lær meg noe nytt» først, og velg så språket.</translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation>&amp;Vis meg</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Innstillinger …</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Innstillingene er lagret.</translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per occasion” so it acts once until its conditions have stopped holding.</source>
        <translation>Alle oppgavene jeg kjører, slik malene laget dem. Dobbeltklikk på en prioritet for å endre den (høyeste vinner); fjern haken ved «Kan avbrytes», så kan ingenting avbryte den; kryss av for «Én gang per anledning», så handler den én gang til betingelsene ikke lenger gjelder.</translation>
    </message>
    <message>
        <source>&amp;Messages to carers…</source>
        <translation>Me&amp;ldinger til omsorgspersoner…</translation>
    </message>
    <message>
        <source>&amp;Export behaviours…</source>
        <translation>&amp;Eksporter oppgaver…</translation>
    </message>
    <message>
        <source>Save the behaviours in a file, to take them to another home</source>
        <translation>Lagre oppgavene i en fil, for å ta dem med til et annet hjem</translation>
    </message>
    <message>
        <source>&amp;Import behaviours…</source>
        <translation>Im&amp;porter oppgaver…</translation>
    </message>
    <message>
        <source>Add the behaviours of a file another home exported</source>
        <translation>Legge til oppgavene fra en fil et annet hjem eksporterte</translation>
    </message>
    <message>
        <source>Export behaviours</source>
        <translation>Eksporter oppgaver</translation>
    </message>
    <message>
        <source>behaviours.json</source>
        <translation>oppgaver.json</translation>
    </message>
    <message>
        <source>Behaviours (*.json)</source>
        <translation>Oppgaver (*.json)</translation>
    </message>
    <message>
        <source>Import behaviours</source>
        <translation>Importer oppgaver</translation>
    </message>
    <message>
        <source>Teach Me – Show Me: %1 (the real house)</source>
        <translation>Teach Me – Show Me: %1 (det ekte huset)</translation>
    </message>
    <message>
        <source>When the house started</source>
        <translation>Da huset startet</translation>
    </message>
    <message>
        <source>The house has started. Please note:</source>
        <translation>Huset har startet. Merk:</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (teachshow simulate lists them all).</source>
        <translation>
            <numerusform>… og %n til (teachshow simulate viser alle).</numerusform>
            <numerusform>… og %n til (teachshow simulate viser alle).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::MessagesDialog</name>
    <message>
        <source>Messages to carers</source>
        <translation>Meldinger til omsorgspersoner</translation>
    </message>
    <message>
        <source>Messages to carers, newest first</source>
        <translation>Meldinger til omsorgspersoner, nyeste først</translation>
    </message>
    <message>
        <source>No messages yet. When a behaviour sends a message to a carer, it shows here.</source>
        <translation>Ingen meldinger ennå. Når en atferd sender en melding til en omsorgsperson, vises den her.</translation>
    </message>
    <message>
        <source>Messages to carers: %1, newest first.</source>
        <translation>Meldinger til omsorgspersoner: %1, nyeste først.</translation>
    </message>
</context>
<context>
    <name>ts::gui::OutboxModel</name>
    <message>
        <source>The messages could not be read: %1</source>
        <translation>Meldingene kunne ikke leses: %1</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Sendt</translation>
    </message>
    <message>
        <source>Could not be sent</source>
        <translation>Kunne ikke sendes</translation>
    </message>
    <message>
        <source>Waiting: no way to send messages is set up</source>
        <translation>Venter: ingen måte å sende meldinger på er satt opp</translation>
    </message>
    <message>
        <source>“%1” asked for it</source>
        <translation>«%1» ba om det</translation>
    </message>
    <message>
        <source>To %1: %2</source>
        <translation>Til %1: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Når</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Til</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Melding</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Hvorfor</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlacePanel</name>
    <message>
        <source>you are</source>
        <translation>du er</translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation>jeg (roboten) er</translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation>Vis meg i huset</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Klikk her, og klikk så på stedet på bildet av huset</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>i mer enn</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Nå&amp;r:</translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation>&amp;I eller ved:</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>i %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>ved %1</translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation>Velg stedet.</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlanPreview</name>
    <message>
        <source>go into the %1</source>
        <translation>kjøre inn i %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>kjøre til %1</translation>
    </message>
    <message>
        <source>come to you</source>
        <translation>komme til deg</translation>
    </message>
    <message>
        <source>pick up the %1</source>
        <translation>plukke opp %1</translation>
    </message>
    <message>
        <source>put the %1 down there</source>
        <translation>sette %1 fra meg der</translation>
    </message>
    <message>
        <source>hand you the %1 on my tray</source>
        <translation>gi deg %1 på brettet mitt</translation>
    </message>
    <message>
        <source>ask you to put the %1 on my tray</source>
        <translation>be deg sette %1 på brettet mitt</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 og %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>“%1”: as the house is now I could not, because %2. You can save it all the same: I plan again each time, and the house may have changed by then.</source>
        <translation>«%1»: slik huset er nå, ville jeg ikke klare det, fordi %2. Du kan lagre det likevel: jeg planlegger på nytt hver gang, og huset kan ha endret seg til da.</translation>
    </message>
    <message>
        <source>“%1”: as the house is now there is nothing to do.</source>
        <translation>«%1»: slik huset er nå, er det ingenting å gjøre.</translation>
    </message>
    <message>
        <source>%1 …</source>
        <translation>%1 …</translation>
    </message>
    <message>
        <source>“%1”: as the house is now I will %2.</source>
        <translation>«%1»: slik huset er nå, vil jeg %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::QuestionBar</name>
    <message>
        <source>The robot asks: %1</source>
        <translation>Roboten spør: %1</translation>
    </message>
    <message>
        <source>Answer the robot: “%1” (Alt+%2)</source>
        <translation>Svar roboten: «%1» (Alt+%2)</translation>
    </message>
    <message>
        <source>The robot&apos;s screen offers:</source>
        <translation>Robotens skjerm tilbyr:</translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation>Det jeg IKKE gjør</translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation>%1: %2 %3, tar fortsatt opp</translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation>%1: %2 %3, %4</translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation>Ting du gjorde som ikke er noen av aktivitetene: Jeg lærer å skille dem fra hverandre.</translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation>Et opptak av «%1». Velg det for å gi det nytt navn eller slette det.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation>Er dette riktig?</translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation>Dette er det du har lært meg. Trykk på «Tilbake» for å endre noe, eller på «Gjør dette fra nå av» når du er fornøyd.</translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation>Navnet jeg viser i listen over det jeg har lært</translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation>Na&amp;vn:</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Vis de tekniske &amp;detaljene</translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation>For installatører: oppgavene, minneflaggene og databasespørringene jeg kommer til å bruke</translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation>Det du har lært meg:</translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation>Når du ber meg om det: %1.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, så </translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation>En ferdighet (en oppgave som andre oppgaver kjører), uten forutsetninger.</translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation>Mal: %1, prioritet %2, %3</translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation>kan avbrytes</translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation>kan ikke avbrytes</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Utløser</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Forutsetning</translation>
    </message>
    <message>
        <source>Also</source>
        <translation>I tillegg</translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation>Lagret nå som disse oppgavene:</translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation>• %1 (prioritet %2, %3)</translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation>Minneflagg (semantiske sensorer): %1</translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation>Når den lagres, lager malene også tilbakestillingsoppgavene og minneflaggene; den tekniske visningen i hovedvinduet viser dem.</translation>
    </message>
    <message>
        <source>Please give it a name, so you can find it in the list (for example “%1”).</source>
        <translation>Gi det et navn, så du finner det i listen (for eksempel «%1»).</translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation>Robotens stemme kan ikke høres på denne datamaskinen, så ordene vises i stedet i en snakkeboble i huset.</translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation>Det jeg har lært å kjenne igjen</translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation>Dette er reglene jeg bruker for å kjenne igjen hver aktivitet. Tallet i parentes viser hvor ofte regelen stemte i det du viste meg.</translation>
    </message>
    <message>
        <source>The rules</source>
        <translation>Reglene</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Vis de &amp;tekniske detaljene</translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation>Hvert regelsett i den boostede C4.5-modellen, og hva den lærte av</translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation>    Lært av %1 øyeblikk med den og %2 andre øyeblikk; boostede C4.5-regler, %3 runder:</translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation>    Runde %1</translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation>Jeg har ikke lært noe ennå. Vis meg en aktivitet, og trykk så på «Lær det».</translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation>Noen på døren</translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation>ingen steder</translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation>%1: %2 siden %3</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Rom</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Nå</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Siden</translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>Test of “%1”</source>
        <translation>Prøve av «%1»</translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation>du ba meg prøve den</translation>
    </message>
    <message>
        <source>The real house gave no sensors.</source>
        <translation>Det ekte huset ga ingen sensorer.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot go faster.</source>
        <translation>Dette er det ekte huset: tiden er den virkelige tiden, den kan ikke gå fortere.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot be paused.</source>
        <translation>Dette er det ekte huset: tiden er den virkelige tiden, den kan ikke settes på pause.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, I cannot jump ahead.</source>
        <translation>Dette er det ekte huset: tiden er den virkelige tiden, jeg kan ikke hoppe fram.</translation>
    </message>
    <message>
        <source>I do not know anything called “%1” any more.</source>
        <translation>Jeg kjenner ikke lenger noe som heter «%1».</translation>
    </message>
    <message>
        <source>“%1”, as you asked</source>
        <translation>«%1», som du ba om</translation>
    </message>
    <message>
        <source>you asked me to do it now</source>
        <translation>du ba meg gjøre det nå</translation>
    </message>
    <message>
        <source>Something could not be saved: %1</source>
        <translation>Noe kunne ikke lagres: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::SettingsDialog</name>
    <message>
        <source>forever</source>
        <translation>for alltid</translation>
    </message>
    <message>
        <source>1 year</source>
        <translation>1 år</translation>
    </message>
    <message numerus="yes">
        <source>%n days</source>
        <translation>
            <numerusform>%n dag</numerusform>
            <numerusform>%n dager</numerusform>
        </translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Innstillinger</translation>
    </message>
    <message>
        <source>Older changes of the sensors are thinned out to save room</source>
        <translation>Eldre endringer i sensorene tynnes ut for å spare plass</translation>
    </message>
    <message>
        <source>&amp;Keep the detailed sensor log for:</source>
        <translation>&amp;Behold den detaljerte sensorloggen i:</translation>
    </message>
    <message>
        <source>What you taught me, what you showed me and what I learnt are always kept.</source>
        <translation>Det du har lært meg, det du har vist meg, og det jeg har lært, blir alltid tatt vare på.</translation>
    </message>
    <message>
        <source>The choice could not be saved: %1</source>
        <translation>Valget kunne ikke lagres: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation>Jeg lærer allerede.</translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation>Trykk først på «Jeg er ferdig»; så kan jeg lære det du viste meg.</translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation>Det er ingenting å lære ennå: Vis meg en aktivitet først.</translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation>Læringen ble stoppet. Det jeg kunne fra før, er beholdt.</translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation>Jeg har lært: %1. Trykk på «Test meg» og gjør det igjen for å se om jeg kjenner det igjen.</translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation>Denne aktiviteten blir tatt opp; gjør deg ferdig først.</translation>
    </message>
    <message>
        <source>I stopped before checking how well I recognise it.</source>
        <translation>Jeg stoppet før jeg sjekket hvor godt jeg kjenner det igjen.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation>1 øyeblikk</translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation>%1 øyeblikk</translation>
    </message>
    <message>
        <source>Show me</source>
        <translation>Vis meg</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Gi nytt navn</translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation>Hva skal denne aktiviteten hete?</translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation>Lærer «%1» … %p %</translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation>Vis meg hva du gjør</translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation>Skriv hva du gjør, trykk på den grønne knappen og gjør det i huset (slå ting på og av, flytt personen). Trykk på den røde knappen når du er ferdig.</translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation>Hva gjør d&amp;u?</translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation>for eksempel: Lager mat</translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation>Noen få ord om hva du gjør, som «Lager mat» eller «Ser på TV»</translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation>&amp;Begynn å vise meg</translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation>&amp;Jeg er ferdig</translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation>Trykk her når du er ferdig med det du viser meg</translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation>Det du viser meg</translation>
    </message>
    <message>
        <source>For</source>
        <translation>Tid</translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation>Det du viser meg nå</translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation>Ta opp det jeg I&amp;KKE gjør</translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation>Gjør andre ting i huset (ingen av aktivitetene dine), så jeg kan skille dem fra hverandre</translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation>Det du har vist meg</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Opptak</translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation>Vis meg mer &amp;av dette</translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation>Ta opp den valgte aktiviteten én gang til, så jeg lærer den bedre</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>Gi n&amp;ytt navn …</translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation>Gi den valgte aktiviteten et annet navn</translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation>Sl&amp;ett …</translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation>Slett det valgte opptaket</translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation>Lær &amp;det</translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation>Lær alle aktivitetene du har vist meg</translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation>Les &amp;reglene</translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation>Se, med ord, hvordan jeg kjenner igjen hver aktivitet</translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation>Test &amp;meg</translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation>Gjør en aktivitet igjen og se om jeg kjenner den igjen</translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation>Stopp l&amp;æringen</translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation>Skriv først hva du gjør inne i «%1», for eksempel «Lager en varm drikk».</translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation>Skriv først hva du gjør, for eksempel «Lager mat».</translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Det navnet er for langt (%1 tegn). Bruk noen få ord, høyst %2 tegn.</translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation>Du viser meg allerede tre aktiviteter inne i hverandre, og dypere kan jeg ikke gå. Trykk først på «Jeg er ferdig».</translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation>Du har allerede vist meg «%1». For å vise meg mer av det, velg et av opptakene nedenfor og trykk på «Vis meg mer av dette»; eller skriv et annet navn.</translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation>Du tar opp det du IKKE gjør; trykk først på «Jeg er ferdig».</translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation>Gjør det i huset nå. Trykk på den røde knappen når det er gjort.</translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation>det du ikke gjør</translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation>«%1» er ferdig. Fortsett, eller trykk på den røde knappen igjen.</translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation>Takk: Jeg lagret %1 av «%2».</translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation>Gjør nå andre ting i huset, ingen av aktivitetene dine. Trykk på den røde knappen når du er ferdig.</translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation>Skriv et navn, for eksempel «Lager mat».</translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation>«%1» heter nå «%2».</translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation>det du IKKE gjør</translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation>Slette dette opptaket av «%1»? Det kan ikke angres.</translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation>Opptaket er slettet. Trykk på «Lær det» for å lære på nytt av det som er igjen.</translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation>Gjør d&amp;u noe som en del av det? Skriv hva:</translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation>&amp;Begynn på dette inne i det</translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation>Begynn på en mindre aktivitet inne i «%1» (opptil tre nivåer)</translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation>Begynn å ta opp det du gjør i huset</translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation>for eksempel: Lager en varm drikk</translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation>Trykk her når «%1» er ferdig</translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation>det jeg IKKE gjør</translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation>Jeg ser på det du gjør som IKKE er en av aktivitetene dine.</translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation>Jeg ser på: «%1».</translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation>Jeg ser på: «%1», inne i «%2».</translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation>Det jeg IKKE gjør</translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation>Lagret så langt: %1.</translation>
    </message>
    <message>
        <source>Checking what I learnt on what you showed me… %p %</source>
        <translation>Jeg sjekker det jeg lærte på det du viste meg … %p %</translation>
    </message>
    <message>
        <source>How well I recognise what you showed me (I checked each demonstration with what I learnt from the others):</source>
        <translation>Hvor godt jeg kjenner igjen det du viste meg (jeg sjekket hver demonstrasjon med det jeg lærte av de andre):</translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation>Gå til et sted</translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation>Komme dit du er</translation>
    </message>
    <message>
        <source>Say something</source>
        <translation>Si noe</translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation>Heve eller senke brettet mitt</translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation>Vente en stund</translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation>Det jeg lærte: «%1»</translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation>Jeg kjører til et sted i huset som du velger.</translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation>Jeg kommer dit du er akkurat da.</translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation>Jeg sier ordene du skriver, høyt og i en snakkeboble.</translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation>Jeg hever brettet mitt (for å bære noe) eller senker det.</translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation>Jeg venter en stund før neste steg.</translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation>Noe jeg har lært før, brukt som ett steg i dette.</translation>
    </message>
    <message>
        <source>Bring me something</source>
        <translation>Hente noe til meg</translation>
    </message>
    <message>
        <source>Take something to a place</source>
        <translation>Ta noe til et sted</translation>
    </message>
    <message>
        <source>Carry something to the table</source>
        <translation>Bære noe til bordet</translation>
    </message>
    <message>
        <source>I fetch a thing you choose and hand it to you, wherever it is then.</source>
        <translation>Jeg henter en ting du velger og gir den til deg, uansett hvor den er da.</translation>
    </message>
    <message>
        <source>I take a thing you choose to a place you choose and put it down there.</source>
        <translation>Jeg tar en ting du velger til et sted du velger og setter den fra meg der.</translation>
    </message>
    <message>
        <source>I carry a thing you choose, such as the meal, to a table on my tray.</source>
        <translation>Jeg bærer en ting du velger, som måltidet, til et bord på brettet mitt.</translation>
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
        <translation>Lær meg noe nytt</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Neste</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Tilbake</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation>&amp;Gjør dette fra nå av</translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation>Gå videre til neste spørsmål</translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation>Gå tilbake og endre det du sa</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Angre</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Gjør om</translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation>Endre «%1»</translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation>%1 (ferdighet)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(ingen)</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Oppgave</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Prioritet</translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation>Kan avbrytes</translation>
    </message>
    <message>
        <source>On</source>
        <translation>På</translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation>Forutsetninger (SQL)</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Handlinger</translation>
    </message>
    <message>
        <source>Ticked: after it has run, it waits until its conditions have stopped holding before it runs again. The same message to a carer is sent at most once in 10 minutes in any case.</source>
        <translation>Avkrysset: etter at den har kjørt, venter den til betingelsene ikke lenger gjelder før den kjører igjen. Den samme meldingen til en omsorgsperson sendes uansett høyst én gang per 10 minutter.</translation>
    </message>
    <message>
        <source>Once per occasion</source>
        <translation>Én gang per anledning</translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation>Test meg</translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation>Gjør aktiviteten igjen i huset. En stolpe blir grønn når jeg tror du gjør den (mer enn 50 % sikker).</translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation>Jeg har ikke lært noen aktivitet ennå. Vis meg en først, og trykk så på «Lær det».</translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation>Hvor sikker jeg var de siste %1 minuttene:</translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation>Tilbake til å vise &amp;meg</translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation>Slutt å teste og gå tilbake til opptak og læring</translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation>%1 (del av «%2»)</translation>
    </message>
    <message>
        <source>Why?</source>
        <translation>Hvorfor?</translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation>Vis reglene bak svaret mitt for «%1»</translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation>Jeg er %1 % sikker på at du holder på med «%2», fordi:</translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation>ingen regel passer med det som skjer nå.</translation>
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
        <translation>Trykk mellomrom for å slå det av eller på</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsPanel</name>
    <message>
        <source>&amp;Things in this room:</source>
        <translation>&amp;Ting i dette rommet:</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Rom</translation>
    </message>
    <message>
        <source>Things in this room</source>
        <translation>Ting i dette rommet</translation>
    </message>
    <message>
        <source>Tick a thing to switch it on or open it; Space switches the one selected.</source>
        <translation>Kryss av en ting for å slå den på eller åpne den; mellomrom slår den valgte av eller på.</translation>
    </message>
    <message>
        <source>Show &amp;names on the house</source>
        <translation>Vis &amp;navn på huset</translation>
    </message>
    <message>
        <source>Write every thing&apos;s name under its picture</source>
        <translation>Skriv navnet på hver ting under bildet</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Hele huset</translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation>Tiden i huset</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation>Stopp klokken i huset (trykk igjen for å fortsette)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Sanntid</translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation>Tiden i huset går %1 ganger fortere</translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation>eks. 11.59</translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation>Skriv et klokkeslett og trykk på «Gå til» for å stille klokken fram dit</translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation>Gå &amp;til</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation>  (satt på pause)</translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation>«%1» er ikke et klokkeslett. Skriv det slik: 11.59 eller 17.00.</translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation>Klokken er stilt fram til %1.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time</source>
        <translation>Dette er det ekte huset: tiden er den virkelige tiden</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation>Hva skal jeg gjøre?</translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation>Dette er det jeg allerede kan gjøre. Velg én ting, fyll inn detaljene og trykk på «Lær det». Du kan lære meg flere steg, det ene etter det andre.</translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation>Ting jeg kan gjøre</translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation>Hvor skal jeg gå?</translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation>Velg et sted i huset fra listen</translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation>&amp;Vis meg i huset</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Klikk her, og klikk så på stedet på bildet av huset</translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation>Jeg kommer dit du er akkurat da.</translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation>&amp;Hva skal jeg si?</translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation>For eksempel: Nå er det tid for medisinen din</translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation>Skriv ordene jeg skal si, og trykk så på Enter eller «Lær det»</translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation>Heve brettet mitt (for å bære noe)</translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation>Senke brettet mitt</translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation>Vente i</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Lær det</translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation>Legg dette steget inn i minnet mitt</translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation>Stegene dine, i rekkefølge</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Flytt &amp;opp</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Fl&amp;ytt ned</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Fjern</translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation>Glem steget som er valgt</translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation>&amp;Jeg kan:</translation>
    </message>
    <message>
        <source>Details:</source>
        <translation>Detaljer:</translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation>Stegene dine, i den &amp;rekkefølgen jeg skal gjøre dem:</translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation>Jeg gjør alt du lærte meg som «%1».</translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation>Jeg kan ikke gå dit. Velg et av stedene i listen.</translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation>Jeg kommer ikke fram til %1 fra der jeg er: veien er stengt. Velg et annet sted.</translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation>Velg først en av tingene jeg kan gjøre, til venstre.</translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation>Velg hvor jeg skal gå.</translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation>Skriv ordene jeg skal si.</translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation>Det er ikke et sted jeg kan gå til. Klikk nærmere et sted (en stol, sofaen, en døråpning), eller velg et fra listen.</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation>Lær meg minst én ting å gjøre: Velg den, fyll inn detaljene og trykk så på «Lær det».</translation>
    </message>
    <message>
        <source>Those words are too long for me to say (%1 letters). Please use at most %2 letters.</source>
        <translation>De ordene er for lange for meg å si (%1 tegn). Bruk høyst %2 tegn.</translation>
    </message>
    <message>
        <source>The words have a character I cannot say (such as a control character). Please type them again.</source>
        <translation>Ordene har et tegn jeg ikke kan si (for eksempel et kontrolltegn). Skriv dem på nytt.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>En&amp;dre</translation>
    </message>
    <message>
        <source>Put the details above in the place of the step that is selected</source>
        <translation>Sett detaljene over i stedet for steget som er valgt</translation>
    </message>
    <message>
        <source>First choose the step to change in the list below.</source>
        <translation>Velg først i listen nedenfor steget som skal endres.</translation>
    </message>
    <message>
        <source>Please choose which thing I should fetch or carry.</source>
        <translation>Velg hvilken ting jeg skal hente eller bære.</translation>
    </message>
    <message>
        <source>Please choose where I should take it.</source>
        <translation>Velg hvor jeg skal ta den.</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation>sekunder</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>minutter</translation>
    </message>
    <message>
        <source>hours</source>
        <translation>timer</translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation>Når skal jeg gjøre det?</translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation>Velg hva som skal få meg til å gjøre det, fyll inn detaljene og trykk på «Lær det». Hvis du lærer meg flere ting, venter jeg til alle stemmer.</translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation>Når noe &amp;skjer i huset</translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation>En dør åpnes, TV-en er på, det ringer på døren …</translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation>Når jeg &amp;holder på med noe</translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation>Noe du har vist meg i «Vis meg», som å lage mat</translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation>Når &amp;du eller jeg er på et sted</translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation>Der du er, eller der jeg er</translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation>På et &amp;klokkeslett eller en dag</translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation>Som en kalender: et klokkeslett, noen dager eller en del av dagen</translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation>&amp;Bare når jeg ber om det</translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation>Jeg lærer det som en ny ferdighet og gjør det når du ber om det, eller som en del av noe annet du lærer meg</translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation>Jeg gjør det ikke av meg selv. Jeg tar det med i listen over det jeg kan gjøre, så du kan bruke det i andre ting du lærer meg, og du kan be meg gjøre det med «Prøv nå» i hovedvinduet.</translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation>Kryss av her når enten dette eller vilkåret over skal være nok</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Lær det</translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation>Legg dette vilkåret inn i minnet mitt</translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation>Når jeg skal gjøre det</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>&amp;Fjern</translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation>Glem vilkåret som er valgt</translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation>&amp;Jeg gjør det når:</translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation>Hvor lenge? Oppgi en tid som er lengre enn null.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation>En påminnelse på et klokkeslett kan ikke kombineres med andre vilkår ennå. Fjern de andre først, eller lær meg den for seg.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation>En påminnelse på et klokkeslett kan ikke kombineres med andre vilkår ennå.</translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation>Det er ikke et av stedene jeg kjenner. Klikk nærmere et sted, eller velg et fra listen.</translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation>Si når jeg skal gjøre det: Velg, fyll inn detaljene og trykk på «Lær det». Eller velg «Bare når jeg ber om det».</translation>
    </message>
    <message>
        <source>First choose the condition to change in the list below.</source>
        <translation>Velg først i listen nedenfor betingelsen som skal endres.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>En&amp;dre</translation>
    </message>
    <message>
        <source>Put the details above in the place of the condition that is selected</source>
        <translation>Sett detaljene over i stedet for betingelsen som er valgt</translation>
    </message>
    <message>
        <source>O&amp;r: another way it can be</source>
        <translation>&amp;Eller: en annen måte det kan være på</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhyDialog</name>
    <message>
        <source>Why didn&apos;t it do it?</source>
        <translation>Hvorfor gjorde den det ikke?</translation>
    </message>
    <message>
        <source>&amp;Behaviour:</source>
        <translation>&amp;Atferd:</translation>
    </message>
    <message>
        <source>&amp;At:</source>
        <translation>&amp;Klokken:</translation>
    </message>
    <message>
        <source>What it waits for, as it was then:</source>
        <translation>Det den venter på, slik det var da:</translation>
    </message>
    <message>
        <source>Its conditions, met or not</source>
        <translation>Betingelsene, oppfylt eller ikke</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Lukk</translation>
    </message>
    <message>
        <source>I have not been taught anything yet, so there is nothing to explain.</source>
        <translation>Jeg har ikke lært noe ennå, så det er ingenting å forklare.</translation>
    </message>
    <message>
        <source>✓ yes: %1</source>
        <translation>✓ ja: %1</translation>
    </message>
    <message>
        <source>✗ no: %1</source>
        <translation>✗ nei: %1</translation>
    </message>
    <message>
        <source>met: %1</source>
        <translation>oppfylt: %1</translation>
    </message>
    <message>
        <source>not met: %1</source>
        <translation>ikke oppfylt: %1</translation>
    </message>
    <message>
        <source>It waits for nothing: it may run at any time.</source>
        <translation>Den venter ikke på noe: den kan kjøre når som helst.</translation>
    </message>
</context>
<context>
    <name>ts::gui::style</name>
    <message>
        <source> minute</source>
        <translation> minutt</translation>
    </message>
    <message>
        <source> minutes</source>
        <translation> minutter</translation>
    </message>
</context>
</TS>
