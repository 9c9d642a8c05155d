<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT">
<context>
    <name>QLineEdit</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Ri&amp;pristina</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>&amp;Taglia</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>&amp;Copia</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>&amp;Incolla</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Elimina</translation>
    </message>
    <message>
        <source>Select All</source>
        <translation>Seleziona tutto</translation>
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
        <translation>Annulla</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Chiudi</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Sì</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;No</translation>
    </message>
</context>
<context>
    <name>QTabBar</name>
    <message>
        <source>Scroll Left</source>
        <translation>Scorri a sinistra</translation>
    </message>
    <message>
        <source>Scroll Right</source>
        <translation>Scorri a destra</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>Commit</source>
        <translation>Conferma</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Aiuto</translation>
    </message>
</context>
<context>
    <name>teachshow</name>
    <message>
        <source>Teach Me - Show Me</source>
        <translation>Teach Me – Show Me</translation>
    </message>
    <message>
        <source>The program could not start:

%1</source>
        <translation>Il programma non è riuscito ad avviarsi:

%1</translation>
    </message>
    <message>
        <source>This database is in use by another program: %1 (process %2) on %3, since %4.</source>
        <translation>Questo database è in uso da un altro programma: %1 (processo %2) su %3, dalle %4.</translation>
    </message>
    <message>
        <source>You can look at it read-only: nothing is saved and the house does not run.</source>
        <translation>Può consultarlo in sola lettura: non viene salvato nulla e la casa non è in funzione.</translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation>&amp;Apri in sola lettura</translation>
    </message>
    <message>
        <source>This database belongs to the house &quot;%1&quot;; replace it with &quot;%2&quot;?</source>
        <translation>Questo database appartiene alla casa «%1»; sostituirla con «%2»?</translation>
    </message>
    <message>
        <source>A backup copy of the database is written first. Sensors the new house lacks keep their history but are no longer shown.</source>
        <translation>Prima viene scritta una copia di backup del database. I sensori che la nuova casa non ha conservano la loro cronologia ma non vengono più mostrati.</translation>
    </message>
    <message>
        <source>&amp;Replace the house</source>
        <translation>&amp;Sostituisci la casa</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>This database is in use by another program.</source>
        <translation>Questo database è in uso da un altro programma.</translation>
    </message>
</context>
<context>
    <name>ts::Actions</name>
    <message>
        <source>send %1 to %2</source>
        <translation>inviare %1 a %2</translation>
    </message>
    <message>
        <source>there is no outbox to send messages from</source>
        <translation>non c’è una casella di posta in uscita da cui inviare i messaggi</translation>
    </message>
    <message>
        <source>go into the %1</source>
        <translation>andare in %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>andare a %1</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1</source>
        <translation>il robot non può andare a %1</translation>
    </message>
    <message>
        <source>go to where I am</source>
        <translation>venire dove si trova Lei</translation>
    </message>
    <message>
        <source>raise the tray</source>
        <translation>alzare il vassoio</translation>
    </message>
    <message>
        <source>lower the tray</source>
        <translation>abbassare il vassoio</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>dire %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>count one more in %1</source>
        <translation>contare uno in più in %1</translation>
    </message>
    <message>
        <source>remember that %1 is %2</source>
        <translation>ricordare che %1 è %2</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>impostare %1 su %2</translation>
    </message>
    <message>
        <source>there is no sensor %1 any more</source>
        <translation>il sensore %1 non esiste più</translation>
    </message>
    <message>
        <source>wait %1</source>
        <translation>aspettare %1</translation>
    </message>
    <message>
        <source>not sent again: the same message went to %1 at %2</source>
        <translation>non inviato di nuovo: lo stesso messaggio è andato a %1 alle %2</translation>
    </message>
    <message>
        <source>white</source>
        <translation>bianco</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>giallo</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rosso</translation>
    </message>
    <message>
        <source>green</source>
        <translation>verde</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>blu</translation>
    </message>
    <message>
        <source>turn the light off</source>
        <translation>spegnere la luce</translation>
    </message>
    <message>
        <source>turn the light %1</source>
        <translation>accendere la luce %1</translation>
    </message>
    <message>
        <source>nod</source>
        <translation>annuire</translation>
    </message>
    <message>
        <source>look down</source>
        <translation>guardare in basso</translation>
    </message>
    <message>
        <source>lean back</source>
        <translation>piegarsi all’indietro</translation>
    </message>
    <message>
        <source>shake the torso</source>
        <translation>scuotere il busto</translation>
    </message>
    <message>
        <source>stand up straight</source>
        <translation>mettersi dritto</translation>
    </message>
    <message>
        <source>ask %1 on the screen (%2)</source>
        <translation>chiedere %1 sullo schermo (%2)</translation>
    </message>
    <message>
        <source>the last step did not work (%1)</source>
        <translation>l&apos;ultimo passo non ha funzionato (%1)</translation>
    </message>
    <message>
        <source>the house changed</source>
        <translation>la casa è cambiata</translation>
    </message>
    <message>
        <source>the house kept changing while I tried</source>
        <translation>la casa continuava a cambiare mentre ci provavo</translation>
    </message>
    <message>
        <source>nothing to do</source>
        <translation>niente da fare</translation>
    </message>
    <message>
        <source>plan again to %1 (%2): %3</source>
        <translation>ripianificare per %1 (%2): %3</translation>
    </message>
    <message>
        <source>plan to %1: %2</source>
        <translation>piano per %1: %2</translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>perché %1</translation>
    </message>
    <message>
        <source>bring me the %1</source>
        <translation>portarmi %1</translation>
    </message>
    <message>
        <source>take the %1 to the %2</source>
        <translation>portare %1 fino a %2</translation>
    </message>
    <message>
        <source>carry the %1 to the %2</source>
        <translation>portare %1 a %2</translation>
    </message>
    <message>
        <source>clear the %1 (things go to the %2)</source>
        <translation>sparecchiare %1 (le cose vanno a %2)</translation>
    </message>
    <message>
        <source>the plans for fetching and carrying could not be read: %1</source>
        <translation>non è stato possibile leggere i piani per prendere e portare: %1</translation>
    </message>
    <message>
        <source>this house has no such object</source>
        <translation>questa casa non ha quell&apos;oggetto</translation>
    </message>
    <message>
        <source>basic</source>
        <translation>neutro</translation>
    </message>
    <message>
        <source>happy</source>
        <translation>felice</translation>
    </message>
    <message>
        <source>sad</source>
        <translation>triste</translation>
    </message>
    <message>
        <source>surprised</source>
        <translation>sorpreso</translation>
    </message>
    <message>
        <source>show a %1 face</source>
        <translation>mostrare un viso %1</translation>
    </message>
    <message>
        <source>offer %1 on the screen</source>
        <translation>offrire %1 sullo schermo</translation>
    </message>
    <message>
        <source>take %1 off the screen</source>
        <translation>togliere %1 dallo schermo</translation>
    </message>
    <message>
        <source>I do not know how to %1</source>
        <translation>non so come %1</translation>
    </message>
    <message>
        <source>I could not work out how to %1: the plan would be too long</source>
        <translation>non ho capito come %1: il piano sarebbe troppo lungo</translation>
    </message>
    <message>
        <source>there is no way I can %1 now</source>
        <translation>non c&apos;è modo che io possa %1 adesso</translation>
    </message>
    <message>
        <source>pick up the %1 onto the tray</source>
        <translation>mettere %1 sul vassoio</translation>
    </message>
    <message>
        <source>put the %1 down here</source>
        <translation>appoggiare %1 qui</translation>
    </message>
    <message>
        <source>offer the %1 on the tray</source>
        <translation>porgere %1 sul vassoio</translation>
    </message>
    <message>
        <source>ask for the %1 to be put on the tray</source>
        <translation>chiedere di mettere %1 sul vassoio</translation>
    </message>
    <message>
        <source>my tray</source>
        <translation>il mio vassoio</translation>
    </message>
    <message>
        <source>you</source>
        <translation>lei</translation>
    </message>
    <message>
        <source>I cannot fetch or carry anything: %1</source>
        <translation>Non posso prendere né portare nulla: %1</translation>
    </message>
    <message>
        <source>A planning file was left out: %1</source>
        <translation>Un file di pianificazione è stato escluso: %1</translation>
    </message>
</context>
<context>
    <name>ts::Behaviours</name>
    <message>
        <source>there is no room for another taught sensor (ids %1 to %2 are all used)</source>
        <translation>non c’è più posto per un altro sensore insegnato (i numeri da %1 a %2 sono tutti usati)</translation>
    </message>
    <message>
        <source>the behaviour needs a name</source>
        <translation>il comportamento ha bisogno di un nome</translation>
    </message>
    <message>
        <source>there is no step for the robot to do</source>
        <translation>non c’è nessun passaggio da fare per il robot</translation>
    </message>
    <message>
        <source>the priority must be between 0 and 1000</source>
        <translation>la priorità deve essere tra 0 e 1000</translation>
    </message>
    <message>
        <source>there are no words to say</source>
        <translation>non ci sono parole da dire</translation>
    </message>
    <message>
        <source>the place %1 is not in this house</source>
        <translation>il posto %1 non è in questa casa</translation>
    </message>
    <message>
        <source>there is no skill called %1</source>
        <translation>non c’è nessuna abilità chiamata %1</translation>
    </message>
    <message>
        <source>there is no behaviour %1</source>
        <translation>non c’è nessun comportamento %1</translation>
    </message>
    <message>
        <source>there is already a behaviour called %1</source>
        <translation>c’è già un comportamento chiamato %1</translation>
    </message>
    <message>
        <source>the behaviour could not be renamed to %1: %2</source>
        <translation>non è stato possibile rinominare il comportamento in %1: %2</translation>
    </message>
    <message>
        <source>the behaviour %1 cannot be used: %2</source>
        <translation>il comportamento %1 non si può usare: %2</translation>
    </message>
    <message>
        <source>a behaviour needs a name</source>
        <translation>un comportamento ha bisogno di un nome</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be saved: %2</source>
        <translation>non è stato possibile salvare il comportamento %1: %2</translation>
    </message>
    <message>
        <source>the action</source>
        <translation>fare il passaggio</translation>
    </message>
    <message>
        <source>could not %1</source>
        <translation>non sono riuscito a %1</translation>
    </message>
    <message>
        <source>could not %1: %2</source>
        <translation>non sono riuscito a %1: %2</translation>
    </message>
    <message>
        <source>part of %1</source>
        <translation>parte di %1</translation>
    </message>
    <message>
        <source>skills run each other too deeply (at %1)</source>
        <translation>le abilità si eseguono a vicenda troppo in profondità (a %1)</translation>
    </message>
    <message>
        <source>skip %1</source>
        <translation>saltare %1</translation>
    </message>
    <message>
        <source>%1 does not hold</source>
        <translation>non è vero che %1</translation>
    </message>
    <message>
        <source>the message to %1 could not be kept: %2</source>
        <translation>non è stato possibile conservare il messaggio per %1: %2</translation>
    </message>
    <message>
        <source>it was changed, disabled or deleted</source>
        <translation>è stato modificato, disattivato o eliminato</translation>
    </message>
    <message>
        <source>%1 no longer holds</source>
        <translation>non è più vero che %1</translation>
    </message>
    <message>
        <source>%1 (priority %2) has a higher priority</source>
        <translation>%1 (priorità %2) ha una priorità più alta</translation>
    </message>
    <message>
        <source>all its actions are done</source>
        <translation>tutti i suoi passaggi sono fatti</translation>
    </message>
    <message>
        <source>it will try again after %1, at %2 at the earliest</source>
        <translation>riproverà dopo %1, non prima delle %2</translation>
    </message>
    <message>
        <source>the skill needs a name</source>
        <translation>l’abilità ha bisogno di un nome</translation>
    </message>
    <message>
        <source>there is no step in the skill %1</source>
        <translation>non c’è nessun passaggio nell’abilità %1</translation>
    </message>
    <message>
        <source> runs </source>
        <translation> esegue </translation>
    </message>
    <message>
        <source>, which runs </source>
        <translation>, che esegue </translation>
    </message>
    <message>
        <source>the skill would run itself for ever: %1</source>
        <translation>l’abilità eseguirebbe se stessa all’infinito: %1</translation>
    </message>
    <message>
        <source>the skill %1 is used by %2</source>
        <translation>l’abilità %1 è usata da %2</translation>
    </message>
    <message>
        <source>Lowers the tray when nothing is on it.</source>
        <translation>Abbassa il vassoio quando non c’è niente sopra.</translation>
    </message>
    <message>
        <source>Goes to the person and lowers the tray if it is empty.</source>
        <translation>Va dalla persona e abbassa il vassoio se è vuoto.</translation>
    </message>
    <message>
        <source>Goes to the place %1.</source>
        <translation>Va al posto %1.</translation>
    </message>
    <message>
        <source>there is no time for the reminder</source>
        <translation>non c’è un orario per il promemoria</translation>
    </message>
    <message>
        <source>the time of the reminder is not a time of day</source>
        <translation>l’orario del promemoria non è un’ora del giorno</translation>
    </message>
    <message>
        <source>a reminder cannot be at midnight itself: choose 00:01 or later</source>
        <translation>un promemoria non può essere esattamente a mezzanotte: scelga 00:01 o più tardi</translation>
    </message>
    <message>
        <source>there are no words for the robot to say</source>
        <translation>non ci sono parole da far dire al robot</translation>
    </message>
    <message>
        <source>the robot can say it again after at most 12 hours</source>
        <translation>il robot può ripeterlo dopo al massimo 12 ore</translation>
    </message>
    <message>
        <source>Every day</source>
        <translation>Ogni giorno</translation>
    </message>
    <message>
        <source>On %1</source>
        <translation>Ogni %1</translation>
    </message>
    <message>
        <source>(no time)</source>
        <translation>(nessun orario)</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>dire %1</translation>
    </message>
    <message>
        <source>%1 at %2: %3.</source>
        <translation>%1 alle %2: %3.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> e </translation>
    </message>
    <message>
        <source>If I have not answered, say it again after %1.</source>
        <translation>Se Lei non ha risposto, lo ripeto dopo %1.</translation>
    </message>
    <message>
        <source>Re-arms %1 for its next day.</source>
        <translation>Riarma %1 per il giorno successivo.</translation>
    </message>
    <message>
        <source>Says %1 again when it was not answered.</source>
        <translation>Ripete %1 quando non c’è stata risposta.</translation>
    </message>
    <message>
        <source>there is no event to react to</source>
        <translation>non c’è nessun evento a cui reagire</translation>
    </message>
    <message>
        <source>(no event)</source>
        <translation>(nessun evento)</translation>
    </message>
    <message>
        <source> while </source>
        <translation> mentre </translation>
    </message>
    <message>
        <source>Whenever %1: %2.</source>
        <translation>Ogni volta che %1: %2.</translation>
    </message>
    <message>
        <source>Once each time it happens.</source>
        <translation>Una sola volta ogni volta che succede.</translation>
    </message>
    <message>
        <source>there is no condition saying when</source>
        <translation>nessuna condizione dice quando</translation>
    </message>
    <message>
        <source>If %1: %2.</source>
        <translation>Se %1: %2.</translation>
    </message>
    <message>
        <source>Once each time this becomes true.</source>
        <translation>Una sola volta ogni volta che diventa vero.</translation>
    </message>
    <message>
        <source>Re-arms %1 once it is over.</source>
        <translation>Riarma %1 quando è finito.</translation>
    </message>
    <message>
        <source>Notices each time it happens, for %1.</source>
        <translation>Nota ogni volta che succede, per %1.</translation>
    </message>
    <message>
        <source>Repeats %1 every %2.</source>
        <translation>Ripete %1 ogni %2.</translation>
    </message>
    <message>
        <source>there is no condition saying what must last</source>
        <translation>nessuna condizione dice che cosa deve durare</translation>
    </message>
    <message>
        <source>how long it must last is missing</source>
        <translation>manca quanto tempo deve durare</translation>
    </message>
    <message>
        <source>how often to repeat cannot be negative</source>
        <translation>ogni quanto ripetere non può essere negativo</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 da più di %2</translation>
    </message>
    <message>
        <source>, and </source>
        <translation>, e </translation>
    </message>
    <message>
        <source>When %1: %2.</source>
        <translation>Quando %1: %2.</translation>
    </message>
    <message>
        <source>Again every %1 while it is still so.</source>
        <translation>Di nuovo ogni %1 finché è ancora così.</translation>
    </message>
    <message>
        <source>Once each time.</source>
        <translation>Una sola volta ogni volta.</translation>
    </message>
    <message>
        <source>there is no condition saying when to start reminding</source>
        <translation>nessuna condizione dice quando cominciare a ricordare</translation>
    </message>
    <message>
        <source>there is no condition saying when to stop reminding</source>
        <translation>nessuna condizione dice quando smettere di ricordare</translation>
    </message>
    <message>
        <source>how often to remind is missing</source>
        <translation>manca ogni quanto ricordare</translation>
    </message>
    <message>
        <source>Again every %1 until %2.</source>
        <translation>Di nuovo ogni %1, fino al momento in cui %2.</translation>
    </message>
    <message>
        <source>I do not remember the house as far back as %1.</source>
        <translation>Non ricordo la casa così indietro come %1.</translation>
    </message>
    <message>
        <source>%1 has not come yet: choose a time before now (%2).</source>
        <translation>%1 non è ancora arrivato: scelga un’ora prima di adesso (%2).</translation>
    </message>
    <message>
        <source>it had not done it yet for this occasion</source>
        <translation>non l’aveva ancora fatto per questa occasione</translation>
    </message>
    <message>
        <source>it had already done it for this occasion (it does it again once the occasion is over)</source>
        <translation>l’aveva già fatto per questa occasione (lo rifà quando l’occasione è passata)</translation>
    </message>
    <message>
        <source>it had already done it for this occasion</source>
        <translation>l’aveva già fatto per questa occasione</translation>
    </message>
    <message>
        <source>At %1 everything it waits for was true, so it could run.</source>
        <translation>Alle %1 tutto ciò che aspetta era vero, quindi poteva partire.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>At %1 it did not run because: %2.</source>
        <translation>Alle %1 non è partito perché: %2.</translation>
    </message>
    <message>
        <source>At %1 you had not taught me %2 yet.</source>
        <translation>Alle %1 Lei non mi aveva ancora insegnato %2.</translation>
    </message>
    <message>
        <source>%1 has no behaviour of its own to look at.</source>
        <translation>%1 non ha un comportamento proprio da esaminare.</translation>
    </message>
    <message>
        <source>it was not so that %1</source>
        <translation>non era così: %1</translation>
    </message>
    <message>
        <source>there is no file name to save to</source>
        <translation>non c’è un nome di file in cui salvare</translation>
    </message>
    <message>
        <source>“%1” could not be written (%2). Choose a folder you may write to.</source>
        <translation>«%1» non è stato scritto (%2). Scelga una cartella in cui può scrivere.</translation>
    </message>
    <message>
        <source>“%1” could not be written completely (%2); nothing was changed.</source>
        <translation>«%1» non è stato scritto per intero (%2); non è cambiato nulla.</translation>
    </message>
    <message>
        <source>the behaviour&apos;s name</source>
        <translation>il nome del comportamento</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1: it is not a place the robot may stand</source>
        <translation>il robot non può andare a %1: non è un posto dove il robot può stare</translation>
    </message>
    <message>
        <source>the skill&apos;s name</source>
        <translation>il nome dell’abilità</translation>
    </message>
    <message>
        <source>the days of the reminder must be from Monday to Sunday</source>
        <translation>i giorni del promemoria devono essere da lunedì a domenica</translation>
    </message>
    <message>
        <source>how long it must last can be at most a year</source>
        <translation>quanto deve durare può essere al massimo un anno</translation>
    </message>
    <message>
        <source>how often to repeat can be at most once a year</source>
        <translation>ogni quanto ripetere può essere al massimo una volta all’anno</translation>
    </message>
    <message>
        <source>how often to remind can be at most once a year</source>
        <translation>ogni quanto ricordare può essere al massimo una volta all’anno</translation>
    </message>
    <message>
        <source>%1 is empty: please type a few words</source>
        <translation>%1 è vuoto: scriva qualche parola</translation>
    </message>
    <message>
        <source>%1 is too long (%2 letters): please use at most %3</source>
        <translation>%1 è troppo lungo (%2 lettere): ne usi al massimo %3</translation>
    </message>
    <message>
        <source>%1 has a character that cannot be shown (such as a NUL or a control character): please type it again</source>
        <translation>%1 contiene un carattere che non si può mostrare (come un NUL o un carattere di controllo): lo scriva di nuovo</translation>
    </message>
    <message>
        <source>the words to say are too long (%1 letters): please use at most %2</source>
        <translation>le parole da dire sono troppo lunghe (%1 lettere): ne usi al massimo %2</translation>
    </message>
    <message>
        <source>the words to say have a character that cannot be said (such as a NUL or a control character): please type them again</source>
        <translation>le parole da dire contengono un carattere che non si può pronunciare (come un NUL o un carattere di controllo): le scriva di nuovo</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its conditions is missing</source>
        <translation>non è stato possibile creare il comportamento %1: manca una delle sue condizioni</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its steps is missing</source>
        <translation>non è stato possibile creare il comportamento %1: manca uno dei suoi passi</translation>
    </message>
    <message>
        <source>skills may run other skills at most %1 deep, but %2 … goes %3 deep</source>
        <translation>le abilità possono eseguire altre abilità al massimo per %1 livelli, ma %2 … arriva a %3 livelli</translation>
    </message>
    <message>
        <source>there are two skills called %1</source>
        <translation>ci sono due abilità chiamate %1</translation>
    </message>
    <message>
        <source>%1 has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type it again</source>
        <translation>%1 contiene un carattere invisibile o che inverte la scrittura (come uno spazio a larghezza zero o un forzamento da destra a sinistra): lo scriva di nuovo</translation>
    </message>
    <message>
        <source>the words to say have an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type them again</source>
        <translation>le parole da dire contengono un carattere invisibile o che inverte la scrittura (come uno spazio a larghezza zero o un forzamento da destra a sinistra): le scriva di nuovo</translation>
    </message>
    <message>
        <source>“%1” is being tested</source>
        <translation>Si sta provando «%1»</translation>
    </message>
    <message>
        <source>the sensor %1</source>
        <translation>il sensore %1</translation>
    </message>
    <message>
        <source>the place %1</source>
        <translation>il posto %1</translation>
    </message>
    <message>
        <source>the room %1</source>
        <translation>la stanza %1</translation>
    </message>
    <message>
        <source>the skill %1</source>
        <translation>l’abilità %1</translation>
    </message>
    <message>
        <source>%1 (used by %2)</source>
        <translation>%1 (usato da %2)</translation>
    </message>
    <message>
        <source>it failed</source>
        <translation>non è riuscito</translation>
    </message>
    <message>
        <source>OK, I&apos;ve done it</source>
        <translation>OK, l&apos;ho fatto</translation>
    </message>
    <message>
        <source>Not now</source>
        <translation>Non ora</translation>
    </message>
    <message>
        <source>Does not say %1 again: it was answered “%2”.</source>
        <translation>Non ripete %1: la risposta è stata «%2».</translation>
    </message>
    <message>
        <source>Notes the answer “%1” to %2: it is said again as taught.</source>
        <translation>Annota la risposta «%1» a %2: verrà ripetuto come insegnato.</translation>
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
        <translation>%1 è %2 da più di %3</translation>
    </message>
    <message>
        <source>either %1</source>
        <translation>o %1</translation>
    </message>
    <message>
        <source>, or </source>
        <translation>, o </translation>
    </message>
    <message>
        <source>%1 is not %2</source>
        <translation>%1 non è %2</translation>
    </message>
    <message>
        <source>it is not so that %1</source>
        <translation>non è vero che %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>not %1</source>
        <translation>diverso da %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>maggiore di %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>minore di %1</translation>
    </message>
    <message>
        <source>%1 is %2</source>
        <translation>%1 è %2</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>la persona</translation>
    </message>
    <message>
        <source>not </source>
        <translation>fuori da </translation>
    </message>
    <message>
        <source>the morning</source>
        <translation>mattina</translation>
    </message>
    <message>
        <source>the afternoon</source>
        <translation>pomeriggio</translation>
    </message>
    <message>
        <source>the evening</source>
        <translation>sera</translation>
    </message>
    <message>
        <source>night</source>
        <translation>notte</translation>
    </message>
    <message>
        <source>it is %1</source>
        <translation>sono le %1</translation>
    </message>
    <message>
        <source>it is after %1</source>
        <translation>sono passate le %1</translation>
    </message>
    <message>
        <source>it is before %1</source>
        <translation>non sono ancora le %1</translation>
    </message>
    <message>
        <source>it is between %1 and %2</source>
        <translation>è tra le %1 e le %2</translation>
    </message>
    <message>
        <source>it is %1 (%2 to %3)</source>
        <translation>è %1 (dalle %2 alle %3)</translation>
    </message>
    <message>
        <source>it is a %1</source>
        <translation>è %1</translation>
    </message>
    <message>
        <source>it is a %1 or %2</source>
        <translation>è %1 o %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>it is any day from %1</source>
        <translation>è un giorno qualsiasi a partire dal %1</translation>
    </message>
    <message>
        <source>it is one of every %1 days, counting from %2</source>
        <translation>è un giorno ogni %1, a partire dal %2</translation>
    </message>
    <message>
        <source>the robot</source>
        <translation>il robot</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>nella stanza %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>nel punto %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray</source>
        <translation>il vassoio del robot</translation>
    </message>
    <message>
        <source>raised</source>
        <comment>the tray</comment>
        <translation>alzato</translation>
    </message>
    <message>
        <source>lowered</source>
        <comment>the tray</comment>
        <translation>abbassato</translation>
    </message>
    <message>
        <source>full</source>
        <comment>the tray</comment>
        <translation>pieno</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>the tray</comment>
        <translation>vuoto</translation>
    </message>
    <message>
        <source>%1 was %2 within the last %3</source>
        <translation>%1 è stato %2 meno di %3 fa</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>da nessuna parte</translation>
    </message>
    <message>
        <source>on the tray</source>
        <translation>sul vassoio</translation>
    </message>
    <message>
        <source>with the person</source>
        <translation>con la persona</translation>
    </message>
</context>
<context>
    <name>ts::Learning</name>
    <message>
        <source>The saved model is damaged: its sensors do not match its rules.</source>
        <translation>Il modello salvato è danneggiato: i suoi sensori non corrispondono alle sue regole.</translation>
    </message>
    <message>
        <source>That activity no longer exists.</source>
        <translation>Questa attività non esiste più.</translation>
    </message>
    <message>
        <source>Nothing has been recorded yet. Please show me &quot;%1&quot; first.</source>
        <translation>Non è ancora stato registrato niente. Prima mi mostri «%1».</translation>
    </message>
    <message>
        <source>There is no recording of &quot;%1&quot; yet. Please show it to me first.</source>
        <translation>Non c’è ancora nessuna registrazione di «%1». Prima me la mostri.</translation>
    </message>
    <message>
        <source>Everything recorded so far is &quot;%1&quot;, so there is nothing to tell it apart from. Please also record what you are NOT doing, or another activity.</source>
        <translation>Tutto quello che è stato registrato finora è «%1», quindi non c’è niente da cui distinguerlo. Registri anche cosa NON sta facendo, oppure un’altra attività.</translation>
    </message>
    <message>
        <source>This activity has not been learnt yet.</source>
        <translation>Questa attività non è ancora stata imparata.</translation>
    </message>
    <message>
        <source>The saved model is damaged and cannot be read; please train it again.</source>
        <translation>Il modello salvato è danneggiato e non si può leggere; prema di nuovo «Impara».</translation>
    </message>
    <message>
        <source>Please give the activity a name, such as &quot;Preparing food&quot;.</source>
        <translation>Dia un nome all’attività, come «Preparare da mangiare».</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot;. Please choose another name.</source>
        <translation>C’è già un’attività chiamata «%1». Scelga un altro nome.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is already the name of a sensor. Please choose another name.</source>
        <translation>«%1» è già il nome di un sensore. Scelga un altro nome.</translation>
    </message>
    <message>
        <source>The activity to put &quot;%1&quot; inside no longer exists.</source>
        <translation>L’attività in cui mettere «%1» non esiste più.</translation>
    </message>
    <message>
        <source>Activities can be nested only three levels deep; &quot;%1&quot; would be a fourth level.</source>
        <translation>Le attività si possono mettere una dentro l’altra solo fino a tre livelli; «%1» sarebbe un quarto livello.</translation>
    </message>
    <message>
        <source>There is no room for another activity; please delete one you no longer need.</source>
        <translation>Non c’è più posto per un’altra attività; ne elimini una che non Le serve più.</translation>
    </message>
    <message>
        <source>A recording is already running; finish it first.</source>
        <translation>C’è già una registrazione in corso; prima la finisca.</translation>
    </message>
    <message>
        <source>What I am not doing</source>
        <translation>Cosa non sto facendo</translation>
    </message>
    <message>
        <source>Start showing me the main activity first.</source>
        <translation>Prima cominci a mostrarmi l’attività principale.</translation>
    </message>
    <message>
        <source>A recording of what you are not doing cannot have a sub-activity.</source>
        <translation>Una registrazione di cosa non sta facendo non può avere una sotto-attività.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot; that is not part of &quot;%2&quot;. Please choose another name.</source>
        <translation>C’è già un’attività chiamata «%1» che non fa parte di «%2». Scelga un altro nome.</translation>
    </message>
    <message>
        <source>Nothing is being recorded.</source>
        <translation>Non si sta registrando niente.</translation>
    </message>
    <message>
        <source>Nothing was recorded: the recording ended before any moment was stored. Please start again and carry on for a little while.</source>
        <translation>Non è stato registrato niente: la registrazione è finita prima che fosse salvato anche un solo momento. Ricominci e continui per un po’.</translation>
    </message>
    <message>
        <source>Please give the recording a name.</source>
        <translation>Dia un nome alla registrazione.</translation>
    </message>
    <message>
        <source>That recording no longer exists.</source>
        <translation>Questa registrazione non esiste più.</translation>
    </message>
    <message>
        <source>This recording is still running; finish it first.</source>
        <translation>Questa registrazione è ancora in corso; prima la finisca.</translation>
    </message>
    <message>
        <source>ALWAYS %1 [%2%]</source>
        <comment>a rule without conditions</comment>
        <translation>SEMPRE %1 [%2%]</translation>
    </message>
    <message>
        <source>IF %1 THEN %2 [%3%]</source>
        <comment>a learnt rule</comment>
        <translation>SE %1 ALLORA %2 [%3%]</translation>
    </message>
    <message>
        <source> AND </source>
        <comment>between the conditions of a rule</comment>
        <translation> E </translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Questo nome è troppo lungo (%1 lettere). Usi poche parole, al massimo %2 lettere.</translation>
    </message>
    <message>
        <source>That name has a character that cannot be shown (such as a NUL or a control character). Please type it again.</source>
        <translation>Questo nome contiene un carattere che non si può mostrare (come un NUL o un carattere di controllo). Lo scriva di nuovo.</translation>
    </message>
    <message>
        <source>That name has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override). Please type it again.</source>
        <translation>Quel nome contiene un carattere invisibile o che inverte la scrittura (come uno spazio a larghezza zero o un forzamento da destra a sinistra). Lo scriva di nuovo.</translation>
    </message>
    <message>
        <source>not %1</source>
        <comment>the other class of an activity&apos;s model: not that activity</comment>
        <translation>non %1</translation>
    </message>
    <message>
        <source>OTHERWISE %1 [%2%]</source>
        <comment>when no learnt rule fits</comment>
        <translation>ALTRIMENTI %1 [%2%]</translation>
    </message>
    <message>
        <source>The check was stopped.</source>
        <translation>La verifica è stata interrotta.</translation>
    </message>
    <message>
        <source>“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I can check myself on one demonstration while learning from the others.</source>
        <translation>«%1»: non posso ancora dire quanto bene lo riconosco. Me lo mostri ancora una volta: così potrò verificarmi su una dimostrazione imparando dalle altre.</translation>
    </message>
    <message>
        <source>I recognised it every time on what you showed me.</source>
        <translation>L’ho riconosciuto ogni volta in ciò che mi ha mostrato.</translation>
    </message>
    <message>
        <source>I did not recognise it on what you showed me. Please show me more of it.</source>
        <translation>Non l’ho riconosciuto in ciò che mi ha mostrato. Me ne mostri ancora, per favore.</translation>
    </message>
    <message>
        <source>I hardly ever recognised it on what you showed me. Please show me more of it.</source>
        <translation>Non l’ho quasi mai riconosciuto in ciò che mi ha mostrato. Me ne mostri ancora, per favore.</translation>
    </message>
    <message>
        <source>I recognised it nearly every time on what you showed me.</source>
        <translation>L’ho riconosciuto quasi ogni volta in ciò che mi ha mostrato.</translation>
    </message>
    <message>
        <source>I recognised it 1 time in 10 on what you showed me.</source>
        <translation>L’ho riconosciuto 1 volta su 10 in ciò che mi ha mostrato.</translation>
    </message>
    <message>
        <source>I recognised it %1 times in 10 on what you showed me.</source>
        <translation>L’ho riconosciuto %1 volte su 10 in ciò che mi ha mostrato.</translation>
    </message>
    <message>
        <source>I often confuse it with “%1”.</source>
        <translation>Lo confondo spesso con «%1».</translation>
    </message>
    <message>
        <source>I also thought it was happening 1 time in 10 when you were doing something else.</source>
        <translation>Ho anche creduto 1 volta su 10 che stesse accadendo mentre faceva altro.</translation>
    </message>
    <message>
        <source>I also thought it was happening %1 times in 10 when you were doing something else.</source>
        <translation>Ho anche creduto %1 volte su 10 che stesse accadendo mentre faceva altro.</translation>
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
        <translation>ero già a ?destination</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are beside it</source>
        <translation>il mio braccio non può prendere ?object e Lei è lì accanto</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are in the room where it is</source>
        <translation>il mio braccio non può prendere ?object e Lei è nella stessa stanza</translation>
    </message>
    <message>
        <source>my arm cannot put the ?object down, so you take it from my tray at the ?destination</source>
        <translation>il mio braccio non può appoggiare ?object: Lei prende ?object dal mio vassoio a ?destination</translation>
    </message>
    <message>
        <source>my tray was full</source>
        <translation>il mio vassoio era pieno</translation>
    </message>
    <message>
        <source>nothing I can pick up is left at the ?surface</source>
        <translation>a ?surface non resta niente che io possa prendere</translation>
    </message>
    <message>
        <source>the ?object can wait for you at the ?table</source>
        <translation>?object può aspettarLa a ?table</translation>
    </message>
    <message>
        <source>the ?object goes to the ?destination</source>
        <translation>?object va portato a ?destination</translation>
    </message>
    <message>
        <source>the ?object is already at the ?destination</source>
        <translation>?object è già a ?destination</translation>
    </message>
    <message>
        <source>the ?object is to be carried to the ?table on my tray</source>
        <translation>bisogna portare ?object a ?table sul mio vassoio</translation>
    </message>
    <message>
        <source>the ?object was already on my tray</source>
        <translation>?object era già sul mio vassoio</translation>
    </message>
    <message>
        <source>the ?object was at the ?place</source>
        <translation>?object era a ?place</translation>
    </message>
    <message>
        <source>the ?object was here at the ?place</source>
        <translation>?object era qui, a ?place</translation>
    </message>
    <message>
        <source>the ?object was on my tray</source>
        <translation>?object era sul mio vassoio</translation>
    </message>
    <message>
        <source>the ?object was still at the ?surface</source>
        <translation>?object era ancora a ?surface</translation>
    </message>
    <message>
        <source>you already have the ?object</source>
        <translation>Lei ha già ?object</translation>
    </message>
    <message>
        <source>you asked for the ?object and you are here</source>
        <translation>Lei ha chiesto ?object ed è qui</translation>
    </message>
    <message>
        <source>you asked for the ?object at the ?destination</source>
        <translation>Lei ha chiesto ?object a ?destination</translation>
    </message>
    <message>
        <source>you asked for the ?object</source>
        <translation>Lei ha chiesto ?object</translation>
    </message>
    <message>
        <source>I cannot carry the ?object to the ?table</source>
        <translation>non posso portare ?object a ?table</translation>
    </message>
    <message>
        <source>I cannot clear the ?surface</source>
        <translation>non posso sparecchiare ?surface</translation>
    </message>
    <message>
        <source>I cannot hand you the ?object</source>
        <translation>non posso porgerLe ?object</translation>
    </message>
    <message>
        <source>I cannot put the ?object at the ?destination</source>
        <translation>non posso appoggiare ?object a ?destination</translation>
    </message>
    <message>
        <source>I cannot take the ?object to the ?destination</source>
        <translation>non posso portare ?object fino a ?destination</translation>
    </message>
    <message>
        <source>the ?object is not anywhere I can reach</source>
        <translation>?object non è in nessun posto che io possa raggiungere</translation>
    </message>
</context>
<context>
    <name>ts::Simulation</name>
    <message>
        <source>Sensor %1 is not something that can be switched.</source>
        <translation>Il sensore %1 non è qualcosa che si possa accendere o spegnere.</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>in piedi</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>cammina</translation>
    </message>
    <message>
        <source>sitting</source>
        <translation>seduto</translation>
    </message>
    <message>
        <source>lying down</source>
        <translation>sdraiato</translation>
    </message>
    <message>
        <source>The person cannot get to %1: it is inside a wall or furniture.</source>
        <translation>La persona non può arrivare a %1: è dentro un muro o un mobile.</translation>
    </message>
    <message>
        <source>The person cannot get to %1 from where they are.</source>
        <translation>La persona non può arrivare a %1 da dove si trova.</translation>
    </message>
    <message>
        <source>A new movement replaced it.</source>
        <translation>Un nuovo spostamento l’ha sostituito.</translation>
    </message>
    <message>
        <source>A new tray command replaced it.</source>
        <translation>Un nuovo comando del vassoio l’ha sostituito.</translation>
    </message>
    <message>
        <source>The robot started saying something else.</source>
        <translation>Il robot ha cominciato a dire un’altra cosa.</translation>
    </message>
    <message>
        <source>There is nothing to say.</source>
        <translation>Non c’è niente da dire.</translation>
    </message>
    <message>
        <source>There is no such command.</source>
        <translation>Questo comando non esiste.</translation>
    </message>
    <message>
        <source>It was cancelled.</source>
        <translation>È stato annullato.</translation>
    </message>
    <message>
        <source>There is no place %1 in this house.</source>
        <translation>Non c’è nessun posto %1 in questa casa.</translation>
    </message>
    <message>
        <source>The robot cannot go to “%1”: it is a place for the person only.</source>
        <translation>Il robot non può andare a «%1»: è un posto solo per la persona.</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>la persona</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time: the way was blocked.</source>
        <translation>Il robot non è riuscito a raggiungere %1 in tempo: la strada era bloccata.</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time.</source>
        <translation>Il robot non è riuscito a raggiungere %1 in tempo.</translation>
    </message>
    <message>
        <source>it is too close to furniture or a wall for the robot to stand there</source>
        <translation>è troppo vicino a un mobile o a un muro perché il robot possa stare lì</translation>
    </message>
    <message>
        <source>the robot is stuck where it is</source>
        <translation>il robot è bloccato dove si trova</translation>
    </message>
    <message>
        <source>there is no way there wide enough for the robot</source>
        <translation>non c’è un passaggio abbastanza largo per il robot</translation>
    </message>
    <message>
        <source>The robot cannot reach %1: %2.</source>
        <translation>Il robot non può raggiungere %1: %2.</translation>
    </message>
    <message>
        <source>Speaking</source>
        <translation>Parla</translation>
    </message>
    <message>
        <source>Waiting for something to do</source>
        <translation>Aspetta qualcosa da fare</translation>
    </message>
    <message>
        <source>Waiting: the way to %1 is blocked</source>
        <translation>Aspetta: la strada verso %1 è bloccata</translation>
    </message>
    <message>
        <source>Turning to face the person</source>
        <translation>Si gira verso la persona</translation>
    </message>
    <message>
        <source>Arriving at %1</source>
        <translation>Arriva a %1</translation>
    </message>
    <message>
        <source>Coming to the person</source>
        <translation>Viene dalla persona</translation>
    </message>
    <message>
        <source>Going to %1</source>
        <translation>Va a %1</translation>
    </message>
    <message>
        <source>There is nothing to switch there.</source>
        <translation>Lì non c’è niente da accendere o spegnere.</translation>
    </message>
    <message>
        <source>This robot cannot ask questions.</source>
        <translation>Questo robot non può fare domande.</translation>
    </message>
    <message>
        <source>The robot started another movement.</source>
        <translation>Il robot ha iniziato un altro movimento.</translation>
    </message>
    <message>
        <source>The robot asked something else.</source>
        <translation>Il robot ha chiesto qualcos’altro.</translation>
    </message>
    <message>
        <source>This is not a signal.</source>
        <translation>Questo non è un segnale.</translation>
    </message>
    <message>
        <source>The robot is not asking anything.</source>
        <translation>Il robot non sta chiedendo nulla.</translation>
    </message>
    <message>
        <source>There is no answer %1: the robot offers %2.</source>
        <translation>Non c’è la risposta %1: il robot ne offre %2.</translation>
    </message>
    <message>
        <source>This is the real house: I only show its things. Switch the %1 itself.</source>
        <translation>Questa è la casa vera: mostro solo le sue cose. Accenda o spenga %1 di persona.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot sit them down.</source>
        <translation>Questa è la casa vera: la persona non è simulata, quindi non posso farla sedere.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot walk them.</source>
        <translation>Questa è la casa vera: la persona non è simulata, quindi non posso farla camminare.</translation>
    </message>
    <message>
        <source>it is on my tray</source>
        <translation>è sul mio vassoio</translation>
    </message>
    <message>
        <source>you have it</source>
        <translation>ce l&apos;ha lei</translation>
    </message>
    <message>
        <source>it is at the %1</source>
        <translation>è a %1</translation>
    </message>
    <message>
        <source>nobody knows where it is</source>
        <translation>nessuno sa dove sia</translation>
    </message>
    <message>
        <source>there is no such object in the house</source>
        <translation>non c&apos;è un oggetto del genere nella casa</translation>
    </message>
    <message>
        <source>my arm cannot pick up the %1</source>
        <translation>il mio braccio non può prendere %1</translation>
    </message>
    <message>
        <source>the %1 is not here: %2</source>
        <translation>%1 non è qui: %2</translation>
    </message>
    <message>
        <source>my tray is full</source>
        <translation>il mio vassoio è pieno</translation>
    </message>
    <message>
        <source>the %1 is not on my tray</source>
        <translation>%1 non è sul mio vassoio</translation>
    </message>
    <message>
        <source>I am not at a place where I can put it down</source>
        <translation>non sono in un posto dove posso appoggiarlo</translation>
    </message>
    <message>
        <source>my arm cannot lift the %1 off the tray</source>
        <translation>il mio braccio non può togliere %1 dal vassoio</translation>
    </message>
    <message>
        <source>Here is the %1.</source>
        <translation>Ecco %1.</translation>
    </message>
    <message>
        <source>Please put the %1 on my tray.</source>
        <translation>Per favore, metta %1 sul mio vassoio.</translation>
    </message>
    <message>
        <source>you did not take the %1</source>
        <translation>non ha preso %1</translation>
    </message>
    <message>
        <source>nobody put the %1 on my tray</source>
        <translation>nessuno ha messo %1 sul mio vassoio</translation>
    </message>
    <message>
        <source>there is no object %1 in the house</source>
        <translation>non c&apos;è nessun oggetto %1 nella casa</translation>
    </message>
    <message>
        <source>you already hold the %1</source>
        <translation>ha già %1 in mano</translation>
    </message>
    <message>
        <source>the robot&apos;s tray is full</source>
        <translation>il vassoio del robot è pieno</translation>
    </message>
    <message>
        <source>there is no place %1 in the house</source>
        <translation>non c&apos;è nessun posto %1 nella casa</translation>
    </message>
    <message>
        <source>On my screen:</source>
        <translation>Sul mio schermo:</translation>
    </message>
    <message>
        <source>%1 is not holding anything.</source>
        <translation>%1 non tiene niente in mano.</translation>
    </message>
    <message>
        <source>Things can be put down on a table, a worktop, a desk or a shelf.</source>
        <translation>Le cose si possono appoggiare su un tavolo, un piano di lavoro, una scrivania o una mensola.</translation>
    </message>
    <message>
        <source>This robot has no arm for objects.</source>
        <translation>Questo robot non ha un braccio per gli oggetti.</translation>
    </message>
</context>
<context>
    <name>ts::Skills</name>
    <message>
        <source>come to me</source>
        <translation>venire da Lei</translation>
    </message>
    <message>
        <source>lower the tray if it is empty</source>
        <translation>abbassare il vassoio se è vuoto</translation>
    </message>
</context>
<context>
    <name>ts::Store</name>
    <message>
        <source>removing the oldest pictures of the history</source>
        <translation>eliminare le immagini più vecchie della cronologia</translation>
    </message>
    <message>
        <source>noting whether the message to %1 was delivered</source>
        <translation>annotare se il messaggio a %1 è stato consegnato</translation>
    </message>
    <message>
        <source>writing the history</source>
        <translation>scrivere la cronologia</translation>
    </message>
    <message>
        <source>removing an activity made for a recording that did not start</source>
        <translation>eliminare un&apos;attività creata per una registrazione che non è iniziata</translation>
    </message>
    <message>
        <source>removing an empty recording</source>
        <translation>eliminare una registrazione vuota</translation>
    </message>
    <message>
        <source>removing an activity made for an empty recording</source>
        <translation>eliminare un&apos;attività creata per una registrazione vuota</translation>
    </message>
    <message>
        <source>recording what the person shows</source>
        <translation>registrare ciò che la persona mostra</translation>
    </message>
    <message>
        <source>saving sensor %1</source>
        <translation>salvare il sensore %1</translation>
    </message>
    <message>
        <source>loading the behaviours again</source>
        <translation>ricaricare i comportamenti</translation>
    </message>
    <message>
        <source>saving the house&apos;s time</source>
        <translation>salvare l&apos;ora della casa</translation>
    </message>
    <message>
        <source>recognising the activities</source>
        <translation>riconoscere le attività</translation>
    </message>
    <message>
        <source>preparing the database</source>
        <translation>preparare il database</translation>
    </message>
    <message>
        <source>undoing a change that failed</source>
        <translation>annullare una modifica non riuscita</translation>
    </message>
    <message>
        <source>thinning the old sensor log</source>
        <translation>sfoltire il vecchio registro dei sensori</translation>
    </message>
    <message>
        <source>saving the sensor changes that waited for a busy database</source>
        <translation>salvare le modifiche dei sensori che aspettavano un database occupato</translation>
    </message>
    <message>
        <source>reading the sensors again after a change was undone</source>
        <translation>rileggere i sensori dopo l&apos;annullamento di una modifica</translation>
    </message>
    <message>
        <source>switching off the appliances whose time is up</source>
        <translation>spegnere gli apparecchi il cui tempo è scaduto</translation>
    </message>
    <message>
        <source>The house&apos;s places could not be read: %1</source>
        <translation>Non è stato possibile leggere i luoghi della casa: %1</translation>
    </message>
    <message>
        <source>The house&apos;s sensors could not be read: %1</source>
        <translation>Non è stato possibile leggere i sensori della casa: %1</translation>
    </message>
    <message>
        <source>sending sensor %1 to the home&apos;s broker</source>
        <translation>invio del sensore %1 al server MQTT della casa</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is going offline</source>
        <translation>avviso al server MQTT che la casa si disconnette</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is online</source>
        <translation>avviso al server MQTT che la casa è connessa</translation>
    </message>
    <message>
        <source>telling the robot to stop</source>
        <translation>richiesta al robot di fermarsi</translation>
    </message>
    <message>
        <source>passing on the robot&apos;s command</source>
        <translation>inoltro del comando del robot</translation>
    </message>
</context>
<context>
    <name>ts::Time</name>
    <message>
        <source>Monday</source>
        <translation>lunedì</translation>
    </message>
    <message>
        <source>Tuesday</source>
        <translation>martedì</translation>
    </message>
    <message>
        <source>Wednesday</source>
        <translation>mercoledì</translation>
    </message>
    <message>
        <source>Thursday</source>
        <translation>giovedì</translation>
    </message>
    <message>
        <source>Friday</source>
        <translation>venerdì</translation>
    </message>
    <message>
        <source>Saturday</source>
        <translation>sabato</translation>
    </message>
    <message>
        <source>Sunday</source>
        <translation>domenica</translation>
    </message>
    <message>
        <source>Mondays</source>
        <translation>lunedì</translation>
    </message>
    <message>
        <source>Tuesdays</source>
        <translation>martedì</translation>
    </message>
    <message>
        <source>Wednesdays</source>
        <translation>mercoledì</translation>
    </message>
    <message>
        <source>Thursdays</source>
        <translation>giovedì</translation>
    </message>
    <message>
        <source>Fridays</source>
        <translation>venerdì</translation>
    </message>
    <message>
        <source>Saturdays</source>
        <translation>sabato</translation>
    </message>
    <message>
        <source>Sundays</source>
        <translation>domenica</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 e %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>1 second</source>
        <translation>1 secondo</translation>
    </message>
    <message>
        <source>%1 seconds</source>
        <translation>%1 secondi</translation>
    </message>
    <message>
        <source>1 minute</source>
        <translation>1 minuto</translation>
    </message>
    <message>
        <source>%1 minutes</source>
        <translation>%1 minuti</translation>
    </message>
    <message>
        <source>1 hour</source>
        <translation>1 ora</translation>
    </message>
    <message>
        <source>%1 hours</source>
        <translation>%1 ore</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 giorno</translation>
    </message>
    <message>
        <source>%1 days</source>
        <translation>%1 giorni</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>hours and minutes: 2 hours 30 minutes</comment>
        <translation>%1 e %2</translation>
    </message>
    <message>
        <source>This house was last run until %1, later than the start, %2: time has moved backwards, so what happened after %2 is ignored.</source>
        <translation>Questa casa è stata eseguita l&apos;ultima volta fino a %1, più tardi dell&apos;inizio, %2: il tempo è tornato indietro, quindi ciò che è successo dopo %2 viene ignorato.</translation>
    </message>
</context>
<context>
    <name>ts::Values</name>
    <message>
        <source>On</source>
        <translation>acceso</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>spento</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>aperto</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>chiuso</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>occupato</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>libero</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>aperto</translation>
    </message>
    <message>
        <source>Flushing</source>
        <translation>in funzione</translation>
    </message>
    <message>
        <source>Ringing</source>
        <translation>attivo</translation>
    </message>
    <message>
        <source>Raised</source>
        <translation>alzato</translation>
    </message>
    <message>
        <source>Lowered</source>
        <translation>abbassato</translation>
    </message>
    <message>
        <source>Full</source>
        <translation>pieno</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>vuoto</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <source>No</source>
        <translation>no</translation>
    </message>
    <message>
        <source>True</source>
        <translation>vero</translation>
    </message>
    <message>
        <source>False</source>
        <translation>falso</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourFiles</name>
    <message>
        <source>The behaviours could not be exported: %1</source>
        <translation>Non è stato possibile esportare i comportamenti: %1</translation>
    </message>
    <message>
        <source>The behaviours could not be written to %1: %2</source>
        <translation>Non è stato possibile scrivere i comportamenti in %1: %2</translation>
    </message>
    <message>
        <source>The behaviours were saved in %1.</source>
        <translation>I comportamenti sono stati salvati in %1.</translation>
    </message>
    <message>
        <source>Nothing was imported: %1</source>
        <translation>Non è stato importato nulla: %1</translation>
    </message>
    <message>
        <source>Nothing was imported: this house lacks what these behaviours use:
%1</source>
        <translation>Non è stato importato nulla: in questa casa manca ciò che questi comportamenti usano:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n behaviour(s) and skill(s) from %1.</source>
        <translation>
            <numerusform>Importato %n comportamento o abilità da %1.</numerusform>
            <numerusform>Importati %n comportamenti e abilità da %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation>Attivo: lo faccio. Faccia clic per disattivarlo.</translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation>Disattivo: per ora non lo faccio. Faccia clic per attivarlo.</translation>
    </message>
    <message>
        <source>on</source>
        <translation>attivo</translation>
    </message>
    <message>
        <source>off</source>
        <translation>disattivo</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Attivo</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>What I do</source>
        <translation>Cosa faccio</translation>
    </message>
    <message>
        <source>I cannot use this behaviour any more: %1</source>
        <translation>Non posso più usare questo comportamento: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation>Cosa mi è stato insegnato</translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation>Non mi è stato ancora insegnato niente. Prema «Mi insegni qualcosa di nuovo» per cominciare.</translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation>Mo&amp;difica</translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation>Aprire il comportamento scelto per modificarlo</translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation>Prova &amp;ora</translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation>Faccio subito il comportamento scelto, nella casa, così Lei può guardare</translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation>Dim&amp;entica</translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation>Smetto di fare il comportamento scelto e lo dimentico</translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation>Dimenticarlo?</translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation>Devo dimenticare «%1»? Smetterò di farlo e non potrà essere recuperato.</translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation>Ho dimenticato «%1».</translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation>Guardi la casa: sto facendo «%1» adesso.</translation>
    </message>
    <message>
        <source>Only when you tell me (s&amp;kills):</source>
        <translation>Solo quando me lo dice (a&amp;bilità):</translation>
    </message>
    <message>
        <source>What I do only when you tell me</source>
        <translation>Quello che faccio solo quando me lo dice</translation>
    </message>
    <message>
        <source>D&amp;o it now</source>
        <translation>Fallo &amp;ora</translation>
    </message>
    <message>
        <source>I do the selected skill now, in the house, so you can watch</source>
        <translation>Faccio ora l&apos;abilità scelta, nella casa, così può guardare</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, poi </translation>
    </message>
    <message>
        <source>First choose, in the list, what I should do.</source>
        <translation>Scelga prima nell&apos;elenco che cosa devo fare.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation>oppure %1</translation>
    </message>
    <message>
        <source>and %1</source>
        <translation>e %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation>non ancora imparato</translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation>%1%: sì, penso che Lei stia facendo questo</translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation>%1%: non penso che Lei stia facendo questo</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceChart</name>
    <message>
        <source>How sure I was over the last minutes</source>
        <translation>Quanto ero sicuro negli ultimi minuti</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation>1 minuto fa</translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation>%1 minuti fa</translation>
    </message>
    <message>
        <source>now</source>
        <translation>adesso</translation>
    </message>
</context>
<context>
    <name>ts::gui::DiaryPanel</name>
    <message>
        <source>At this time (a reminder)</source>
        <translation>A quest’ora (un promemoria)</translation>
    </message>
    <message>
        <source>After this time</source>
        <translation>Dopo quest’ora</translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation>Prima di quest’ora</translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation>Tra due orari</translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation>Di mattina</translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation>Di pomeriggio</translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation>Di sera</translation>
    </message>
    <message>
        <source>At night</source>
        <translation>Di notte</translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation>Solo in alcuni giorni</translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation>per esempio 17:00 o 9:30</translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation>Scriva un’ora come 17:00, 9:30 o 12:30</translation>
    </message>
    <message>
        <source>and</source>
        <translation>e</translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation>per esempio 18:00</translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation>non ricordare di nuovo</translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation>Se Lei non ha risposto, lo ripeto dopo questo tempo</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Q&amp;uando:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>Or&amp;a:</translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation>In questi giorni
(nessuno spuntato: ogni giorno):</translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation>Ricordare di nuovo do&amp;po:</translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation>Scriva l’ora, per esempio 17:00 o 9:30.</translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation>L’ora «%1» non esiste sull’orologio. La scriva come 17:00, 9:30 o 12:30.</translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation>I due orari sono uguali. Indichi un’ora di inizio e un’ora di fine più tarda.</translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation>Spunti i giorni.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DoingPanel</name>
    <message>
        <source>When I &amp;see you:</source>
        <translation>Q&amp;uando La vedo:</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation>Non mi ha ancora mostrato niente di quello che fa. Usi «Mi mostri» nella finestra principale per mostrarmi, per esempio, come prepara da mangiare; poi comparirà qui.</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>«%1»</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation>Non mi ha ancora mostrato niente di quello che fa, quindi non posso aspettarlo.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation>Dire: %1</translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation>Nuovo comportamento</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation>Prima mi insegni almeno una cosa da fare.</translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation>Mi dica quando farlo, oppure scelga «Solo su richiesta».</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation>Un promemoria a un’ora precisa non si può ancora combinare con altre condizioni. Tolga le altre condizioni, oppure me le insegni come un comportamento a parte.</translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation>Un promemoria ha bisogno di parole da dire. Torni indietro e aggiunga un passaggio «Dire qualcosa».</translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation>In un promemoria dico le parole per ultime. Torni indietro e sposti il passaggio «Dire» alla fine.</translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation>Le condizioni unite da «oppure» devono avere gli stessi tempi.</translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation>In un comportamento si può usare una sola durata. Dia la stessa durata a ogni «da più di».</translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation>Solo una cosa può essere «appena succede». Le altre possono essere «finché è così».</translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation>«Appena succede» e «da più di» non si possono usare insieme.</translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation>Questo comportamento è stato scritto nella vista tecnica; si può modificare lì.</translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation>ogni giorno alle %1</translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation>ogni %1 alle %2</translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation>, e di nuovo dopo %1 se Lei non ha risposto</translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation>appena %1</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 da più di %2</translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation>, e di nuovo ogni %1 finché dura</translation>
    </message>
    <message>
        <source>It is so already: “%1” waits until it changes and becomes so again. If you mean “while it is so”, choose that.</source>
        <translation>È già così: «%1» aspetta che cambi e torni così. Se intende «finché è così», scelga quello.</translation>
    </message>
    <message>
        <source>“%1” is always so: it does not change when I do it.</source>
        <translation>«%1» è sempre così: non cambia quando lo faccio.</translation>
    </message>
    <message>
        <source>You taught me “%1” twice; once is enough.</source>
        <translation>Mi ha insegnato «%1» due volte; una basta.</translation>
    </message>
    <message>
        <source>“%1” and “%2” are both moments: they will almost never happen at the same time, so I would hardly ever do it. Make one of them “while it is so” or “at some time within the last”.</source>
        <translation>«%1» e «%2» sono due momenti: non accadranno quasi mai insieme, quindi non lo farei quasi mai. Metta uno dei due su «finché è così» o «in un momento degli ultimi».</translation>
    </message>
    <message>
        <source>“%1” lasts only a moment: together with other conditions I would hardly ever find them all so. Choose “the moment it happens” or “at some time within the last”.</source>
        <translation>«%1» dura solo un attimo: insieme ad altre condizioni non le troverei quasi mai tutte vere. Scelga «nel momento in cui accade» o «in un momento degli ultimi».</translation>
    </message>
    <message>
        <source>“%1” is either so or not, so this is always true: I would do it all the time.</source>
        <translation>«%1» o è così o non lo è, quindi questo è sempre vero: lo farei sempre.</translation>
    </message>
    <message>
        <source>“%1” cannot be two things at once, so I would never do it.</source>
        <translation>«%1» non può essere due cose insieme, quindi non lo farei mai.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation>l’aggiunta di un passaggio</translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation>la rimozione di un passaggio</translation>
    </message>
    <message>
        <source>move a step</source>
        <translation>lo spostamento di un passaggio</translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation>l’aggiunta di una condizione</translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation>la rimozione di una condizione</translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation>«solo su richiesta»</translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation>la fine di «solo su richiesta»</translation>
    </message>
    <message>
        <source>name it</source>
        <translation>il cambio di nome</translation>
    </message>
    <message>
        <source>change a step</source>
        <translation>cambiare un passo</translation>
    </message>
    <message>
        <source>change a condition</source>
        <translation>cambiare una condizione</translation>
    </message>
</context>
<context>
    <name>ts::gui::FetchDetails</name>
    <message>
        <source>Choose one of the things in the house</source>
        <translation>Scelga uno degli oggetti della casa</translation>
    </message>
    <message>
        <source>Choose where in the house it should go</source>
        <translation>Scelga dove deve andare nella casa</translation>
    </message>
    <message>
        <source>What should I &amp;take?</source>
        <translation>Che cosa devo &amp;portare?</translation>
    </message>
    <message>
        <source>&amp;Where should I take it?</source>
        <translation>&amp;Dove devo portarlo?</translation>
    </message>
    <message>
        <source>I put it down there, or hand it over there when my arm cannot.</source>
        <translation>Lo appoggio lì, oppure lo porgo lì quando il mio braccio non può.</translation>
    </message>
    <message>
        <source>To which &amp;table?</source>
        <translation>A quale &amp;tavolo?</translation>
    </message>
    <message>
        <source>I carry it on my tray; what my arm cannot pick up, you put on my tray.</source>
        <translation>Lo porto sul mio vassoio; ciò che il mio braccio non può prendere, lo mette lei sul mio vassoio.</translation>
    </message>
    <message>
        <source>What should I &amp;bring you?</source>
        <translation>Che cosa le devo &amp;portare?</translation>
    </message>
    <message>
        <source>I look for it where it is at the time, and bring it to wherever you are.</source>
        <translation>Lo cerco dove si trova in quel momento e glielo porto ovunque lei sia.</translation>
    </message>
    <message>
        <source>What should I carr&amp;y?</source>
        <translation>Che cosa devo traspo&amp;rtare?</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation>Ho cominciato «%1»</translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation>Ho fermato «%1»</translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation>Ho interrotto «%1» per qualcosa di più importante</translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation>Ho finito «%1»</translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation>Non sono riuscito a finire «%1»: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Quando</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Cosa ho fatto</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Perché</translation>
    </message>
    <message>
        <source> and </source>
        <translation> e </translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>perché %1</translation>
    </message>
    <message>
        <source>all its steps are done</source>
        <translation>tutti i suoi passaggi sono fatti</translation>
    </message>
    <message>
        <source>it had done what it was for</source>
        <translation>aveva fatto ciò per cui c’era</translation>
    </message>
    <message>
        <source>At %1 on %2: %3.</source>
        <translation>Alle %1 di %2: %3.</translation>
    </message>
    <message>
        <source>This is “%1”, which you taught me: %2</source>
        <translation>È «%1», che Lei mi ha insegnato: %2</translation>
    </message>
    <message>
        <source>It went wrong: %1. Then %2.</source>
        <translation>Non è riuscito: %1. Poi %2.</translation>
    </message>
    <message>
        <source>It stopped because %1.</source>
        <translation>Si è fermato perché %1.</translation>
    </message>
    <message>
        <source>I did it because %1.</source>
        <translation>L’ho fatto perché %1.</translation>
    </message>
    <message>
        <source>This step is %1.</source>
        <translation>Questo passaggio è %1.</translation>
    </message>
    <message>
        <source>you had not answered the reminder yet</source>
        <translation>non aveva ancora risposto al promemoria</translation>
    </message>
    <message>
        <source>you answered “%1”</source>
        <translation>ha risposto «%1»</translation>
    </message>
    <message>
        <source>Stopped repeating “%1”</source>
        <translation>Ho smesso di ripetere «%1»</translation>
    </message>
    <message>
        <source>Will repeat “%1” as taught</source>
        <translation>Ripeterò «%1» come insegnato</translation>
    </message>
    <message>
        <source>Started “%1” again</source>
        <translation>Ho ricominciato «%1»</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryPanel</name>
    <message>
        <source>Da&amp;y:</source>
        <translation>&amp;Giorno:</translation>
    </message>
    <message>
        <source>◀ &amp;Before</source>
        <translation>◀ P&amp;rima</translation>
    </message>
    <message>
        <source>Show the day before</source>
        <translation>Mostrare il giorno prima</translation>
    </message>
    <message>
        <source>The day shown</source>
        <translation>Il giorno mostrato</translation>
    </message>
    <message>
        <source>&amp;After ▶</source>
        <translation>&amp;Dopo ▶</translation>
    </message>
    <message>
        <source>Show the day after</source>
        <translation>Mostrare il giorno dopo</translation>
    </message>
    <message>
        <source>T&amp;oday</source>
        <translation>&amp;Oggi</translation>
    </message>
    <message>
        <source>Show today (in the house&apos;s time)</source>
        <translation>Mostrare oggi (nell’ora della casa)</translation>
    </message>
    <message>
        <source>Which behaviour to show</source>
        <translation>Quale comportamento mostrare</translation>
    </message>
    <message>
        <source>Show the robot&apos;s helper ste&amp;ps</source>
        <translation>Mostrare i passaggi ausiliari del ro&amp;bot</translation>
    </message>
    <message>
        <source>Also list the small steps a taught behaviour uses to do things once per occasion</source>
        <translation>Mostrare anche i piccoli passaggi con cui un comportamento insegnato fa qualcosa una volta per occasione</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Quello che ho fatto</translation>
    </message>
    <message>
        <source>The house at that moment</source>
        <translation>La casa in quel momento</translation>
    </message>
    <message>
        <source>Why, in full</source>
        <translation>Perché, per esteso</translation>
    </message>
    <message>
        <source>Choose a behaviour and a time: I say which of its conditions were not met then</source>
        <translation>Scelga un comportamento e un’ora: Le dico quali delle sue condizioni non erano soddisfatte allora</translation>
    </message>
    <message>
        <source>E&amp;xport to CSV…</source>
        <translation>&amp;Esportare in CSV…</translation>
    </message>
    <message>
        <source>Save the entries listed here as a file a spreadsheet can open</source>
        <translation>Salvare le voci elencate qui in un file che un foglio di calcolo può aprire</translation>
    </message>
    <message>
        <source>All behaviours</source>
        <translation>Tutti i comportamenti</translation>
    </message>
    <message>
        <source>I did nothing on this day that is listed here.</source>
        <translation>Quel giorno non ho fatto niente di ciò che è elencato qui.</translation>
    </message>
    <message>
        <source>Choose a line to see the house at that moment and why.</source>
        <translation>Scelga una riga per vedere la casa in quel momento e il perché.</translation>
    </message>
    <message>
        <source>No picture was taken for this moment.</source>
        <translation>Per questo momento non è stata presa alcuna immagine.</translation>
    </message>
    <message>
        <source>date</source>
        <translation>data</translation>
    </message>
    <message>
        <source>time</source>
        <translation>ora</translation>
    </message>
    <message>
        <source>behaviour</source>
        <translation>comportamento</translation>
    </message>
    <message>
        <source>event</source>
        <translation>evento</translation>
    </message>
    <message>
        <source>what</source>
        <translation>cosa</translation>
    </message>
    <message>
        <source>why</source>
        <translation>perché</translation>
    </message>
    <message>
        <source>what-the-robot-did-%1.csv</source>
        <translation>cosa-ha-fatto-il-robot-%1.csv</translation>
    </message>
    <message>
        <source>Export to CSV</source>
        <translation>Esportare in CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>File CSV (*.csv);;Tutti i file (*)</translation>
    </message>
    <message>
        <source>Could not export</source>
        <translation>Impossibile esportare</translation>
    </message>
    <message>
        <source>The list was not saved: %1</source>
        <translation>L’elenco non è stato salvato: %1</translation>
    </message>
    <message>
        <source>started</source>
        <translation>iniziato</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>fermato</translation>
    </message>
    <message>
        <source>broken off</source>
        <translation>interrotto</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>finito</translation>
    </message>
    <message>
        <source>step</source>
        <translation>passaggio</translation>
    </message>
    <message>
        <source>went wrong</source>
        <translation>non riuscito</translation>
    </message>
    <message>
        <source>Sho&amp;w only:</source>
        <translation>&amp;Quale comportamento:</translation>
    </message>
    <message>
        <source>Why d&amp;idn&apos;t it do it?…</source>
        <translation>Perc&amp;hé non l’ha fatto?…</translation>
    </message>
    <message>
        <source>Saved 1 line to %1.</source>
        <translation>Salvata 1 riga in %1.</translation>
    </message>
    <message>
        <source>Saved %1 lines to %2.</source>
        <translation>Salvate %1 righe in %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HousePanel</name>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation>L’oggetto nella stanza: una porta, una luce, la TV, un posto a sedere…</translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation>Nella sta&amp;nza:</translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation>L’ogg&amp;etto:</translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation>St&amp;ato:</translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation>finché è così</translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation>appena succede (una volta ogni volta)</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>da più di</translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation>a un certo punto nell’ultimo periodo di</translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation>Per le cose che durano solo un momento, come il campanello</translation>
    </message>
    <message>
        <source>never</source>
        <translation>mai</translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation>Se è ancora così, lo rifaccio dopo questo tempo. «mai»: una volta sola.</translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation>    e di n&amp;uovo ogni</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Tutta la casa</translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation>Scelga l’oggetto nella stanza.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation>La casa</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Faccia clic sul posto nella casa.</translation>
    </message>
    <message>
        <source>Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation>Fai clic sull&apos;immagine di una luce, della TV o di una porta per cambiarla. Fai clic sul pavimento per andarci, su un posto per sederti. Trascinati per spostarti. La rotellina del mouse ingrandisce.</translation>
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
        <translation>Non c’è una traduzione in «%1».</translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation>La traduzione in «%1» manca in questo programma.</translation>
    </message>
</context>
<context>
    <name>ts::gui::MainWindow</name>
    <message>
        <source>Teach Me – Show Me: %1</source>
        <translation>Teach Me – Show Me – %1</translation>
    </message>
    <message>
        <source>The robot has not said anything yet.</source>
        <translation>Il robot non ha ancora detto niente.</translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation>Mi insegni qualcosa di &amp;nuovo</translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation>Insegnare al robot cosa fare, e quando (Ctrl+N)</translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation>Cosa mi ha in&amp;segnato</translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation>Cosa ho fa&amp;tto</translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation>La &amp;casa</translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation>Il robot ha detto: «%1» (alle %2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Programma</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation>&amp;Insegna</translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation>Mi insegni qualcosa di &amp;nuovo…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visualizza</translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation>Testo più &amp;grande</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>Testo più &amp;piccolo</translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation>Parla ad &amp;alta voce</translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation>Il robot dice le sue parole ad alta voce, oltre che nel fumetto</translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation>&amp;Dettagli tecnici (per gli installatori)</translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation>Dimensione del testo %1%</translation>
    </message>
    <message>
        <source>The house now</source>
        <translation>La casa adesso</translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation>Dettagli tecnici: tutti i comportamenti che eseguo</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Faccia clic sul posto nella casa.</translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation>Lo farò d’ora in poi.</translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation>Mi insegni qualcosa di nuovo</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation>Prima finisca o annulli quello che mi sta insegnando, poi scelga la lingua.</translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation>Mi &amp;mostri</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Impostazioni…</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Impostazioni salvate.</translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per occasion” so it acts once until its conditions have stopped holding.</source>
        <translation>Tutti i comportamenti che eseguo, così come li hanno creati i modelli. Faccia doppio clic su una priorità per cambiarla (vince la più alta); tolga la spunta a «Interrompibile» perché niente possa interromperlo; spunti «Una volta per occasione» perché agisca una sola volta finché le sue condizioni non smettono di valere.</translation>
    </message>
    <message>
        <source>&amp;Messages to carers…</source>
        <translation>&amp;Messaggi ai familiari e assistenti…</translation>
    </message>
    <message>
        <source>&amp;Export behaviours…</source>
        <translation>Es&amp;porta comportamenti…</translation>
    </message>
    <message>
        <source>Save the behaviours in a file, to take them to another home</source>
        <translation>Salvare i comportamenti in un file, per portarli in un’altra casa</translation>
    </message>
    <message>
        <source>&amp;Import behaviours…</source>
        <translation>Imp&amp;orta comportamenti…</translation>
    </message>
    <message>
        <source>Add the behaviours of a file another home exported</source>
        <translation>Aggiungere i comportamenti di un file esportato da un’altra casa</translation>
    </message>
    <message>
        <source>Export behaviours</source>
        <translation>Esporta comportamenti</translation>
    </message>
    <message>
        <source>behaviours.json</source>
        <translation>comportamenti.json</translation>
    </message>
    <message>
        <source>Behaviours (*.json)</source>
        <translation>Comportamenti (*.json)</translation>
    </message>
    <message>
        <source>Import behaviours</source>
        <translation>Importa comportamenti</translation>
    </message>
    <message>
        <source>Teach Me – Show Me: %1 (the real house)</source>
        <translation>Teach Me – Show Me: %1 (la casa vera)</translation>
    </message>
    <message>
        <source>When the house started</source>
        <translation>All&apos;avvio della casa</translation>
    </message>
    <message>
        <source>The house has started. Please note:</source>
        <translation>La casa si è avviata. Da notare:</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (teachshow simulate lists them all).</source>
        <translation>
            <numerusform>… e altre %n (teachshow simulate le elenca tutte).</numerusform>
            <numerusform>… e altre %n (teachshow simulate le elenca tutte).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::MessagesDialog</name>
    <message>
        <source>Messages to carers</source>
        <translation>Messaggi ai familiari e assistenti</translation>
    </message>
    <message>
        <source>Messages to carers, newest first</source>
        <translation>Messaggi ai familiari e assistenti, i più recenti prima</translation>
    </message>
    <message>
        <source>No messages yet. When a behaviour sends a message to a carer, it shows here.</source>
        <translation>Ancora nessun messaggio. Quando un comportamento invia un messaggio a un assistente, compare qui.</translation>
    </message>
    <message>
        <source>Messages to carers: %1, newest first.</source>
        <translation>Messaggi ai familiari e assistenti: %1, i più recenti prima.</translation>
    </message>
</context>
<context>
    <name>ts::gui::OutboxModel</name>
    <message>
        <source>The messages could not be read: %1</source>
        <translation>Non è stato possibile leggere i messaggi: %1</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Inviato</translation>
    </message>
    <message>
        <source>Could not be sent</source>
        <translation>Non è stato possibile inviarlo</translation>
    </message>
    <message>
        <source>Waiting: no way to send messages is set up</source>
        <translation>In attesa: non è configurato alcun modo per inviare messaggi</translation>
    </message>
    <message>
        <source>“%1” asked for it</source>
        <translation>«%1» lo ha chiesto</translation>
    </message>
    <message>
        <source>To %1: %2</source>
        <translation>A %1: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Quando</translation>
    </message>
    <message>
        <source>To</source>
        <translation>A</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Messaggio</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Perché</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlacePanel</name>
    <message>
        <source>you are</source>
        <translation>Lei è</translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation>io (il robot) sono</translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation>Me lo mostri sulla casa</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Faccia clic qui, poi sul posto nell’immagine della casa</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>da più di</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Q&amp;uando:</translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation>Dov&amp;e:</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>nella stanza %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>nel punto %1</translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation>Scelga il posto.</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlanPreview</name>
    <message>
        <source>go into the %1</source>
        <translation>entrare in %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>andare a %1</translation>
    </message>
    <message>
        <source>come to you</source>
        <translation>venire da lei</translation>
    </message>
    <message>
        <source>pick up the %1</source>
        <translation>prendere %1</translation>
    </message>
    <message>
        <source>put the %1 down there</source>
        <translation>appoggiare %1 lì</translation>
    </message>
    <message>
        <source>hand you the %1 on my tray</source>
        <translation>porgerle %1 sul mio vassoio</translation>
    </message>
    <message>
        <source>ask you to put the %1 on my tray</source>
        <translation>chiederle di mettere %1 sul mio vassoio</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 e %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>“%1”: as the house is now I could not, because %2. You can save it all the same: I plan again each time, and the house may have changed by then.</source>
        <translation>«%1»: con la casa com’è ora non potrei, perché %2. Può salvarlo comunque: ripianifico ogni volta, e nel frattempo la casa potrebbe essere cambiata.</translation>
    </message>
    <message>
        <source>“%1”: as the house is now there is nothing to do.</source>
        <translation>«%1»: con la casa com’è ora non c’è nulla da fare.</translation>
    </message>
    <message>
        <source>%1 …</source>
        <translation>%1 …</translation>
    </message>
    <message>
        <source>“%1”: as the house is now I will %2.</source>
        <translation>«%1»: con la casa com’è ora dovrò %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::QuestionBar</name>
    <message>
        <source>The robot asks: %1</source>
        <translation>Il robot chiede: %1</translation>
    </message>
    <message>
        <source>Answer the robot: “%1” (Alt+%2)</source>
        <translation>Rispondere al robot: «%1» (Alt+%2)</translation>
    </message>
    <message>
        <source>The robot&apos;s screen offers:</source>
        <translation>Lo schermo del robot offre:</translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation>Cosa NON sto facendo</translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation>%1: %2 %3, registrazione in corso</translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation>%1: %2 %3, %4</translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation>Cose che Lei ha fatto che non sono nessuna delle attività: imparo a distinguerle.</translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation>Una registrazione di «%1». La selezioni per rinominarla o eliminarla.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation>È giusto così?</translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation>Ecco cosa mi ha insegnato. Prema «Indietro» per cambiare qualcosa, oppure «D’ora in poi me lo faccia fare» quando Le va bene.</translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation>Il nome che mostro nell’elenco delle cose che mi sono state insegnate</translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Mostra i dettagli &amp;tecnici</translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation>Per gli installatori: i comportamenti, gli indicatori di memoria e le interrogazioni del database che userò</translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation>Cosa mi ha insegnato:</translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation>Quando me lo chiede: %1.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, poi </translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation>Un’abilità (un comportamento eseguito da altri comportamenti), senza precondizioni.</translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation>Modello: %1, priorità %2, %3</translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation>interrompibile</translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation>non interrompibile</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Evento scatenante</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Precondizione</translation>
    </message>
    <message>
        <source>Also</source>
        <translation>Inoltre</translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation>Salvato ora come questi comportamenti:</translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation>• %1 (priorità %2, %3)</translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation>Indicatori di memoria (sensori semantici): %1</translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation>Al salvataggio i modelli creano anche i comportamenti di azzeramento e gli indicatori di memoria; la vista tecnica nella finestra principale li elenca.</translation>
    </message>
    <message>
        <source>Please give it a name, so you can find it in the list (for example “%1”).</source>
        <translation>Gli dia un nome, così lo trova nell&apos;elenco (per esempio «%1»).</translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation>La voce del robot non si può sentire su questo computer, quindi le sue parole compaiono invece in un fumetto nella casa.</translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation>Cosa ho imparato</translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation>Queste sono le regole che uso per riconoscere ogni attività. Il numero tra parentesi dice quanto spesso la regola era giusta in quello che Lei mi ha mostrato.</translation>
    </message>
    <message>
        <source>The rules</source>
        <translation>Le regole</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Mostra i dettagli &amp;tecnici</translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation>Ogni insieme di regole del modello C4.5 con boosting, e da cosa ha imparato</translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation>    Imparato da %1 momenti dell’attività e da %2 altri momenti; regole C4.5 con boosting, %3 prove:</translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation>    Prova %1</translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation>Non ho ancora imparato niente. Mi mostri un’attività, poi prema «Impara».</translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation>Qualcuno alla porta</translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation>da nessuna parte</translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation>%1: %2 da %3</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensore</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Stanza</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Adesso</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Da</translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>Test of “%1”</source>
        <translation>Prova di «%1»</translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation>Lei mi ha chiesto di provarlo</translation>
    </message>
    <message>
        <source>The real house gave no sensors.</source>
        <translation>La casa vera non ha fornito sensori.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot go faster.</source>
        <translation>Questa è la casa vera: il suo tempo è il tempo reale, non può andare più veloce.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot be paused.</source>
        <translation>Questa è la casa vera: il suo tempo è il tempo reale, non può essere messo in pausa.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, I cannot jump ahead.</source>
        <translation>Questa è la casa vera: il suo tempo è il tempo reale, non posso saltare avanti.</translation>
    </message>
    <message>
        <source>I do not know anything called “%1” any more.</source>
        <translation>Non conosco più niente che si chiami «%1».</translation>
    </message>
    <message>
        <source>“%1”, as you asked</source>
        <translation>«%1», come ha chiesto</translation>
    </message>
    <message>
        <source>you asked me to do it now</source>
        <translation>mi ha chiesto di farlo ora</translation>
    </message>
    <message>
        <source>Something could not be saved: %1</source>
        <translation>Non è stato possibile salvare qualcosa: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::SettingsDialog</name>
    <message>
        <source>forever</source>
        <translation>per sempre</translation>
    </message>
    <message>
        <source>1 year</source>
        <translation>1 anno</translation>
    </message>
    <message numerus="yes">
        <source>%n days</source>
        <translation>
            <numerusform>%n giorno</numerusform>
            <numerusform>%n giorni</numerusform>
        </translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <source>Older changes of the sensors are thinned out to save room</source>
        <translation>I cambiamenti più vecchi dei sensori vengono sfoltiti per risparmiare spazio</translation>
    </message>
    <message>
        <source>&amp;Keep the detailed sensor log for:</source>
        <translation>&amp;Conservare il registro dettagliato dei sensori per:</translation>
    </message>
    <message>
        <source>What you taught me, what you showed me and what I learnt are always kept.</source>
        <translation>Quello che Lei mi ha insegnato, quello che mi ha mostrato e quello che ho imparato si conservano sempre.</translation>
    </message>
    <message>
        <source>The choice could not be saved: %1</source>
        <translation>Non è stato possibile salvare la scelta: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation>Sto già imparando.</translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation>Prima prema «Ho finito»; poi potrò imparare quello che mi ha mostrato.</translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation>Non c’è ancora niente da imparare: prima mi mostri un’attività.</translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation>L’apprendimento è stato interrotto. Quello che sapevo prima resta.</translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation>Ho imparato: %1. Prema «Mi metta alla prova» e lo rifaccia per vedere se lo riconosco.</translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation>Questa attività è in registrazione; prima finisca, per favore.</translation>
    </message>
    <message>
        <source>I stopped before checking how well I recognise it.</source>
        <translation>Mi sono fermato prima di verificare quanto bene lo riconosco.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation>1 momento</translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation>%1 momenti</translation>
    </message>
    <message>
        <source>Show me</source>
        <translation>Mi mostri</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Rinomina</translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation>Come deve chiamarsi questa attività?</translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation>Sto imparando «%1»… %p%</translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation>Mi mostri cosa fa</translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation>Scriva cosa sta facendo, prema il pulsante verde e lo faccia nella casa (accenda e spenga le cose, sposti la persona). Prema il pulsante rosso quando ha finito.</translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation>Che cosa sta &amp;facendo?</translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation>per esempio: Preparare da mangiare</translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation>Poche parole per quello che sta facendo, come «Preparare da mangiare» o «Guardare la TV»</translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation>Ini&amp;zi a mostrarmi</translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation>&amp;Ho finito</translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation>Prema qui quando ha finito quello che mi sta mostrando</translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation>Cosa mi sta mostrando</translation>
    </message>
    <message>
        <source>For</source>
        <translation>Durata</translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation>Cosa mi sta mostrando adesso</translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation>Registra cosa NON sto facen&amp;do</translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation>Faccia altre cose nella casa (nessuna delle Sue attività), così imparo a distinguerle</translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation>Cosa mi ha mostrato</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Registrazioni</translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation>Mi mostri ancora &amp;questa</translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation>Registrare ancora una volta l’attività scelta, così la imparo meglio</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>Cam&amp;bia nome…</translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation>Dare un altro nome all’attività scelta</translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation>&amp;Elimina…</translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation>Eliminare la registrazione scelta</translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation>Impa&amp;ra</translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation>Imparare tutte le attività che mi ha mostrato</translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation>Leggi le re&amp;gole</translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation>Vedere, a parole, come riconosco ogni attività</translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation>Mi metta alla pr&amp;ova</translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation>Rifaccia un’attività e veda se la riconosco</translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation>Inte&amp;rrompi l’apprendimento</translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation>Prima scriva cosa sta facendo dentro «%1», per esempio «Preparare una bevanda calda».</translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation>Prima scriva cosa sta facendo, per esempio «Preparare da mangiare».</translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Questo nome è troppo lungo (%1 lettere). Usi poche parole, al massimo %2 lettere.</translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation>Mi sta già mostrando tre attività una dentro l’altra, ed è il massimo per me. Prima prema «Ho finito».</translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation>Mi ha già mostrato «%1». Per mostrarmene di più, scelga una delle sue registrazioni qui sotto e prema «Mi mostri ancora questa»; oppure scriva un altro nome.</translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation>Sta registrando cosa NON sta facendo; prima prema «Ho finito».</translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation>Adesso lo faccia nella casa. Prema il pulsante rosso quando ha finito.</translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation>cosa non sta facendo</translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation>«%1» è finito. Continui, oppure prema di nuovo il pulsante rosso.</translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation>Grazie: ho salvato %1 di «%2».</translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation>Adesso faccia altre cose nella casa, nessuna delle Sue attività. Prema il pulsante rosso quando ha finito.</translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation>Scriva un nome, per esempio «Preparare da mangiare».</translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation>«%1» ora si chiama «%2».</translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation>cosa NON sta facendo</translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation>Eliminare questa registrazione di «%1»? Non si potrà tornare indietro.</translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation>La registrazione è stata eliminata. Prema «Impara» per imparare di nuovo da quello che resta.</translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation>Sta &amp;facendo qualcosa che ne fa parte? Scriva che cosa:</translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation>Ini&amp;zi questo all’interno</translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation>Iniziare un’attività più piccola dentro «%1» (fino a tre livelli)</translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation>Iniziare a registrare cosa fa nella casa</translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation>per esempio: Preparare una bevanda calda</translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation>Prema qui quando «%1» è finito</translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation>cosa NON sto facendo</translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation>Sto guardando cosa fa che NON è una delle Sue attività.</translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation>Sto guardando: «%1».</translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation>Sto guardando: «%1», dentro «%2».</translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation>Cosa NON sto facendo</translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation>Salvato finora: %1.</translation>
    </message>
    <message>
        <source>Checking what I learnt on what you showed me… %p %</source>
        <translation>Verifico ciò che ho imparato su ciò che mi ha mostrato… %p%</translation>
    </message>
    <message>
        <source>How well I recognise what you showed me (I checked each demonstration with what I learnt from the others):</source>
        <translation>Quanto bene riconosco ciò che mi ha mostrato (ho verificato ogni dimostrazione con ciò che ho imparato dalle altre):</translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation>Andare in un posto</translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation>Venire dove si trova Lei</translation>
    </message>
    <message>
        <source>Say something</source>
        <translation>Dire qualcosa</translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation>Alzare o abbassare il mio vassoio</translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation>Aspettare un po’</translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation>Cosa ho imparato: «%1»</translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation>Vado in un posto della casa che sceglie Lei.</translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation>Vengo dovunque Lei si trovi in quel momento.</translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation>Dico le parole che Lei scrive, ad alta voce e in un fumetto.</translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation>Alzo il mio vassoio (per portare qualcosa) o lo abbasso.</translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation>Aspetto un po’ prima del passaggio successivo.</translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation>Qualcosa che ho imparato prima, usato come un passaggio di questo.</translation>
    </message>
    <message>
        <source>Bring me something</source>
        <translation>Portarmi qualcosa</translation>
    </message>
    <message>
        <source>Take something to a place</source>
        <translation>Portare qualcosa in un posto</translation>
    </message>
    <message>
        <source>Carry something to the table</source>
        <translation>Portare qualcosa al tavolo</translation>
    </message>
    <message>
        <source>I fetch a thing you choose and hand it to you, wherever it is then.</source>
        <translation>Prendo un oggetto che sceglie lei e glielo porgo, ovunque si trovi in quel momento.</translation>
    </message>
    <message>
        <source>I take a thing you choose to a place you choose and put it down there.</source>
        <translation>Porto un oggetto che sceglie lei in un posto che sceglie lei e lo appoggio lì.</translation>
    </message>
    <message>
        <source>I carry a thing you choose, such as the meal, to a table on my tray.</source>
        <translation>Porto un oggetto che sceglie lei, come il pasto, a un tavolo sul mio vassoio.</translation>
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
        <translation>Mi insegni qualcosa di nuovo</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>A&amp;vanti</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Indietro</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation>D’ora in poi me lo &amp;faccia fare</translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation>Passare alla domanda successiva</translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation>Tornare indietro e cambiare quello che ha detto</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Ripristina</translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation>Modifica «%1»</translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation>%1 (abilità)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(nessuna)</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Comportamento</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Priorità</translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation>Interrompibile</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Attivo</translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation>Precondizioni (SQL)</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Azioni</translation>
    </message>
    <message>
        <source>Ticked: after it has run, it waits until its conditions have stopped holding before it runs again. The same message to a carer is sent at most once in 10 minutes in any case.</source>
        <translation>Spuntato: dopo essere stato eseguito, aspetta che le sue condizioni non valgano più prima di essere eseguito di nuovo. In ogni caso, lo stesso messaggio a chi assiste viene inviato al massimo una volta ogni 10 minuti.</translation>
    </message>
    <message>
        <source>Once per occasion</source>
        <translation>Una volta per occasione</translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation>Mi metta alla prova</translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation>Rifaccia l’attività nella casa. Una barra diventa verde quando penso che Lei la stia facendo (sicuro per più del 50%).</translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation>Non ho ancora imparato nessuna attività. Prima me ne mostri una, poi prema «Impara».</translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation>Quanto ero sicuro negli ultimi %1 minuti:</translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation>&amp;Riprenda a mostrarmi</translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation>Smettere di provare e tornare a registrare e imparare</translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation>%1 (parte di «%2»)</translation>
    </message>
    <message>
        <source>Why?</source>
        <translation>Perché?</translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation>Mostrare le regole dietro la mia risposta per «%1»</translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation>Sono sicuro al %1% che Lei sta facendo «%2», perché:</translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation>nessuna regola corrisponde a quello che succede adesso.</translation>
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
        <translation>Premi Spazio per cambiarlo</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsPanel</name>
    <message>
        <source>&amp;Things in this room:</source>
        <translation>&amp;Cose in questa stanza:</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Stanza</translation>
    </message>
    <message>
        <source>Things in this room</source>
        <translation>Cose in questa stanza</translation>
    </message>
    <message>
        <source>Tick a thing to switch it on or open it; Space switches the one selected.</source>
        <translation>Spunta una cosa per accenderla o aprirla; Spazio cambia quella scelta.</translation>
    </message>
    <message>
        <source>Show &amp;names on the house</source>
        <translation>Mostra i &amp;nomi</translation>
    </message>
    <message>
        <source>Write every thing&apos;s name under its picture</source>
        <translation>Scrivi il nome di ogni cosa sotto la sua immagine</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Tutta la casa</translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation>L’ora nella casa</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>Pa&amp;usa</translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation>Fermare l’orologio della casa (prema di nuovo per continuare)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Tempo reale</translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation>Il tempo nella casa scorre %1 volte più veloce</translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation>es. 11:59</translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation>Scriva un’ora e prema «Avanza fino a» per portare l’orologio avanti fino a quell’ora</translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation>&amp;Avanza fino a</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation>  (in pausa)</translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation>«%1» non è un’ora dell’orologio. La scriva come 11:59 o 17:00.</translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation>L’orologio è andato avanti fino alle %1.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time</source>
        <translation>Questa è la casa vera: il suo tempo è il tempo reale</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation>Cosa devo fare?</translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation>Queste sono le cose che so già fare. Ne scelga una, compili i dettagli e prema «Impara». Può insegnarmi diversi passaggi, uno dopo l’altro.</translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation>Cose che so fare</translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation>Dove devo andare?</translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation>Scelga un posto della casa dall’elenco</translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation>Me lo mostri sulla &amp;casa</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Faccia clic qui, poi sul posto nell’immagine della casa</translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation>Verrò dovunque Lei si trovi in quel momento.</translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation>Cosa devo &amp;dire?</translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation>Per esempio: È ora di prendere la medicina</translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation>Scriva le parole che devo dire, poi prema Invio o «Impara»</translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation>Alzare il mio vassoio (per portare qualcosa)</translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation>Abbassare il mio vassoio</translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation>Aspettare</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>Impa&amp;ra</translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation>Mettere questo passaggio nella mia memoria</translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation>I passaggi, in ordine</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Sposta &amp;su</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Sposta &amp;giù</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Togli</translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation>Dimenticare il passaggio selezionato</translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation>&amp;Posso:</translation>
    </message>
    <message>
        <source>Details:</source>
        <translation>Dettagli:</translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation>I passaggi, nell’&amp;ordine in cui li farò:</translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation>Farò tutto quello che mi ha insegnato con il nome «%1».</translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation>Non posso andare lì. Scelga uno dei posti dell’elenco.</translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation>Non riesco a raggiungere %1 da dove sono: la strada è bloccata. Scelga un altro posto.</translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation>Prima scelga una delle cose che so fare, a sinistra.</translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation>Scelga dove devo andare.</translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation>Scriva le parole che devo dire.</translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation>Non è un posto dove posso andare. Faccia clic più vicino a un posto (una sedia, il divano, una porta) o ne scelga uno dall’elenco.</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation>Mi insegni almeno una cosa da fare: la scelga, compili i dettagli, poi prema «Impara».</translation>
    </message>
    <message>
        <source>Those words are too long for me to say (%1 letters). Please use at most %2 letters.</source>
        <translation>Queste parole sono troppo lunghe da dire per me (%1 lettere). Usi al massimo %2 lettere.</translation>
    </message>
    <message>
        <source>The words have a character I cannot say (such as a control character). Please type them again.</source>
        <translation>Le parole contengono un carattere che non posso dire (come un carattere di controllo). Le scriva di nuovo.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>Cam&amp;bia</translation>
    </message>
    <message>
        <source>Put the details above in the place of the step that is selected</source>
        <translation>Mettere i dettagli qui sopra al posto del passo scelto</translation>
    </message>
    <message>
        <source>First choose the step to change in the list below.</source>
        <translation>Scelga prima nell&apos;elenco qui sotto il passo da cambiare.</translation>
    </message>
    <message>
        <source>Please choose which thing I should fetch or carry.</source>
        <translation>Scelga quale oggetto devo prendere o portare.</translation>
    </message>
    <message>
        <source>Please choose where I should take it.</source>
        <translation>Scelga dove devo portarlo.</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation>secondi</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>minuti</translation>
    </message>
    <message>
        <source>hours</source>
        <translation>ore</translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation>Quando devo farlo?</translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation>Scelga che cosa deve farmelo fare, compili i dettagli e prema «Impara». Se mi insegna più cose, aspetto finché sono tutte vere.</translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation>Quando succede qualcosa in &amp;casa</translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation>Si apre una porta, la TV è accesa, suona il campanello…</translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation>Quando Lei sta facen&amp;do qualcosa</translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation>Qualcosa che mi ha mostrato in «Mi mostri», come preparare da mangiare</translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation>Quando Lei o io siamo in un &amp;luogo</translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation>Dove si trova Lei, o dove sono io</translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation>A un’ora o in un &amp;giorno</translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation>Come un’agenda: un’ora, alcuni giorni, o una parte della giornata</translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation>&amp;Solo su richiesta</translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation>Lo imparo come una nuova abilità e lo faccio quando me lo chiede, o come parte di qualcos’altro che mi insegna</translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation>Non lo farò da solo. Lo terrò nell’elenco delle cose che so fare, così potrà usarlo in altre cose che mi insegna, e potrà chiedermi di farlo con «Prova ora» nella finestra principale.</translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation>Spunti qui quando basta questa condizione o quella sopra</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>Impa&amp;ra</translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation>Mettere questa condizione nella mia memoria</translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation>Quando lo farò</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>&amp;Togli</translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation>Dimenticare la condizione selezionata</translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation>Lo farò &amp;quando:</translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation>Per quanto tempo? Indichi un tempo maggiore di zero.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation>Un promemoria a un’ora precisa non si può ancora combinare con altre condizioni. Prima tolga le altre, oppure me lo insegni a parte.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation>Un promemoria a un’ora precisa non si può ancora combinare con altre condizioni.</translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation>Non è uno dei posti che conosco. Faccia clic più vicino a un posto o ne scelga uno dall’elenco.</translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation>Mi dica quando devo farlo: scelga, compili i dettagli e prema «Impara». Oppure scelga «Solo su richiesta».</translation>
    </message>
    <message>
        <source>First choose the condition to change in the list below.</source>
        <translation>Scelga prima nell&apos;elenco qui sotto la condizione da cambiare.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>Cam&amp;bia</translation>
    </message>
    <message>
        <source>Put the details above in the place of the condition that is selected</source>
        <translation>Mettere i dettagli qui sopra al posto della condizione scelta</translation>
    </message>
    <message>
        <source>O&amp;r: another way it can be</source>
        <translation>&amp;Oppure: un’altra possibilità</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhyDialog</name>
    <message>
        <source>Why didn&apos;t it do it?</source>
        <translation>Perché non l’ha fatto?</translation>
    </message>
    <message>
        <source>&amp;Behaviour:</source>
        <translation>&amp;Comportamento:</translation>
    </message>
    <message>
        <source>&amp;At:</source>
        <translation>&amp;Alle:</translation>
    </message>
    <message>
        <source>What it waits for, as it was then:</source>
        <translation>Ciò che aspetta, com’era allora:</translation>
    </message>
    <message>
        <source>Its conditions, met or not</source>
        <translation>Le sue condizioni, soddisfatte o no</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>C&amp;hiudi</translation>
    </message>
    <message>
        <source>I have not been taught anything yet, so there is nothing to explain.</source>
        <translation>Non mi è stato ancora insegnato nulla, quindi non c’è niente da spiegare.</translation>
    </message>
    <message>
        <source>✓ yes: %1</source>
        <translation>✓ sì: %1</translation>
    </message>
    <message>
        <source>✗ no: %1</source>
        <translation>✗ no: %1</translation>
    </message>
    <message>
        <source>met: %1</source>
        <translation>soddisfatta: %1</translation>
    </message>
    <message>
        <source>not met: %1</source>
        <translation>non soddisfatta: %1</translation>
    </message>
    <message>
        <source>It waits for nothing: it may run at any time.</source>
        <translation>Non aspetta nulla: può partire in qualsiasi momento.</translation>
    </message>
</context>
<context>
    <name>ts::gui::style</name>
    <message>
        <source> minute</source>
        <translation> minuto</translation>
    </message>
    <message>
        <source> minutes</source>
        <translation> minuti</translation>
    </message>
</context>
</TS>
