<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>QLineEdit</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>Co&amp;uper</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>&amp;Copier</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>Co&amp;ller</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>Select All</source>
        <translation>Tout sélectionner</translation>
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
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Oui</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Non</translation>
    </message>
</context>
<context>
    <name>QTabBar</name>
    <message>
        <source>Scroll Left</source>
        <translation>Défiler vers la gauche</translation>
    </message>
    <message>
        <source>Scroll Right</source>
        <translation>Défiler vers la droite</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>Commit</source>
        <translation>Valider</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Aide</translation>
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
        <translation>Le programme n’a pas pu démarrer&#xa0;:

%1</translation>
    </message>
    <message>
        <source>This database is in use by another program: %1 (process %2) on %3, since %4.</source>
        <translation>Cette base de données est utilisée par un autre programme : %1 (processus %2) sur %3, depuis %4.</translation>
    </message>
    <message>
        <source>You can look at it read-only: nothing is saved and the house does not run.</source>
        <translation>Vous pouvez la consulter en lecture seule : rien n’est enregistré et la maison ne fonctionne pas.</translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation>&amp;Ouvrir en lecture seule</translation>
    </message>
    <message>
        <source>This database belongs to the house &quot;%1&quot;; replace it with &quot;%2&quot;?</source>
        <translation>Cette base de données appartient à la maison « %1 » ; la remplacer par « %2 » ?</translation>
    </message>
    <message>
        <source>A backup copy of the database is written first. Sensors the new house lacks keep their history but are no longer shown.</source>
        <translation>Une copie de sauvegarde de la base de données est d’abord écrite. Les capteurs absents de la nouvelle maison gardent leur historique mais ne sont plus affichés.</translation>
    </message>
    <message>
        <source>&amp;Replace the house</source>
        <translation>&amp;Remplacer la maison</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>This database is in use by another program.</source>
        <translation>Cette base de données est utilisée par un autre programme.</translation>
    </message>
</context>
<context>
    <name>ts::Actions</name>
    <message>
        <source>send %1 to %2</source>
        <translation>envoyer %1 à %2</translation>
    </message>
    <message>
        <source>there is no outbox to send messages from</source>
        <translation>il n’y a pas de boîte d’envoi pour envoyer des messages</translation>
    </message>
    <message>
        <source>go into the %1</source>
        <translation>aller dans %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>aller à %1</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1</source>
        <translation>le robot ne peut pas aller à %1</translation>
    </message>
    <message>
        <source>go to where I am</source>
        <translation>venir là où vous êtes</translation>
    </message>
    <message>
        <source>raise the tray</source>
        <translation>lever le plateau</translation>
    </message>
    <message>
        <source>lower the tray</source>
        <translation>baisser le plateau</translation>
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
        <translation>compter un de plus dans %1</translation>
    </message>
    <message>
        <source>remember that %1 is %2</source>
        <translation>retenir que %1 est %2</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>mettre %1 sur %2</translation>
    </message>
    <message>
        <source>there is no sensor %1 any more</source>
        <translation>le capteur %1 n’existe plus</translation>
    </message>
    <message>
        <source>wait %1</source>
        <translation>attendre %1</translation>
    </message>
    <message>
        <source>not sent again: the same message went to %1 at %2</source>
        <translation>pas renvoyé : le même message a été envoyé à %1 à %2</translation>
    </message>
    <message>
        <source>white</source>
        <translation>blanc</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>jaune</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rouge</translation>
    </message>
    <message>
        <source>green</source>
        <translation>vert</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>bleu</translation>
    </message>
    <message>
        <source>turn the light off</source>
        <translation>éteindre la lumière</translation>
    </message>
    <message>
        <source>turn the light %1</source>
        <translation>mettre la lumière en %1</translation>
    </message>
    <message>
        <source>nod</source>
        <translation>hocher la tête</translation>
    </message>
    <message>
        <source>look down</source>
        <translation>regarder vers le bas</translation>
    </message>
    <message>
        <source>lean back</source>
        <translation>se pencher en arrière</translation>
    </message>
    <message>
        <source>shake the torso</source>
        <translation>secouer le torse</translation>
    </message>
    <message>
        <source>stand up straight</source>
        <translation>se tenir droit</translation>
    </message>
    <message>
        <source>ask %1 on the screen (%2)</source>
        <translation>demander %1 sur l’écran (%2)</translation>
    </message>
    <message>
        <source>the last step did not work (%1)</source>
        <translation>la dernière étape n&apos;a pas marché (%1)</translation>
    </message>
    <message>
        <source>the house changed</source>
        <translation>la maison a changé</translation>
    </message>
    <message>
        <source>the house kept changing while I tried</source>
        <translation>la maison n&apos;a pas cessé de changer pendant que j&apos;essayais</translation>
    </message>
    <message>
        <source>nothing to do</source>
        <translation>rien à faire</translation>
    </message>
    <message>
        <source>plan again to %1 (%2): %3</source>
        <translation>nouveau plan pour %1 (%2) : %3</translation>
    </message>
    <message>
        <source>plan to %1: %2</source>
        <translation>plan pour %1 : %2</translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>parce que %1</translation>
    </message>
    <message>
        <source>bring me the %1</source>
        <translation>m&apos;apporter %1</translation>
    </message>
    <message>
        <source>take the %1 to the %2</source>
        <translation>emporter %1 jusqu&apos;à %2</translation>
    </message>
    <message>
        <source>carry the %1 to the %2</source>
        <translation>porter %1 jusqu&apos;à %2</translation>
    </message>
    <message>
        <source>clear the %1 (things go to the %2)</source>
        <translation>débarrasser %1 (les choses vont à %2)</translation>
    </message>
    <message>
        <source>the plans for fetching and carrying could not be read: %1</source>
        <translation>les plans pour aller chercher et porter n&apos;ont pas pu être lus : %1</translation>
    </message>
    <message>
        <source>this house has no such object</source>
        <translation>cette maison n&apos;a pas cet objet</translation>
    </message>
    <message>
        <source>basic</source>
        <translation>neutre</translation>
    </message>
    <message>
        <source>happy</source>
        <translation>joyeux</translation>
    </message>
    <message>
        <source>sad</source>
        <translation>triste</translation>
    </message>
    <message>
        <source>surprised</source>
        <translation>surpris</translation>
    </message>
    <message>
        <source>show a %1 face</source>
        <translation>montrer un visage %1</translation>
    </message>
    <message>
        <source>offer %1 on the screen</source>
        <translation>proposer %1 à l’écran</translation>
    </message>
    <message>
        <source>take %1 off the screen</source>
        <translation>retirer %1 de l’écran</translation>
    </message>
    <message>
        <source>I do not know how to %1</source>
        <translation>je ne sais pas %1</translation>
    </message>
    <message>
        <source>I could not work out how to %1: the plan would be too long</source>
        <translation>je n&apos;ai pas trouvé comment %1 : le plan serait trop long</translation>
    </message>
    <message>
        <source>there is no way I can %1 now</source>
        <translation>je ne peux pas %1 maintenant</translation>
    </message>
    <message>
        <source>pick up the %1 onto the tray</source>
        <translation>mettre %1 sur le plateau</translation>
    </message>
    <message>
        <source>put the %1 down here</source>
        <translation>poser %1 ici</translation>
    </message>
    <message>
        <source>offer the %1 on the tray</source>
        <translation>présenter %1 sur le plateau</translation>
    </message>
    <message>
        <source>ask for the %1 to be put on the tray</source>
        <translation>demander que l&apos;on pose %1 sur le plateau</translation>
    </message>
    <message>
        <source>my tray</source>
        <translation>mon plateau</translation>
    </message>
    <message>
        <source>you</source>
        <translation>vous</translation>
    </message>
    <message>
        <source>I cannot fetch or carry anything: %1</source>
        <translation>Je ne peux rien aller chercher ni porter : %1</translation>
    </message>
    <message>
        <source>A planning file was left out: %1</source>
        <translation>Un fichier de planification a été laissé de côté : %1</translation>
    </message>
</context>
<context>
    <name>ts::Behaviours</name>
    <message>
        <source>there is no room for another taught sensor (ids %1 to %2 are all used)</source>
        <translation>il n’y a plus de place pour un autre capteur appris (les numéros %1 à %2 sont tous utilisés)</translation>
    </message>
    <message>
        <source>the behaviour needs a name</source>
        <translation>le comportement a besoin d’un nom</translation>
    </message>
    <message>
        <source>there is no step for the robot to do</source>
        <translation>il n’y a aucune étape à faire pour le robot</translation>
    </message>
    <message>
        <source>the priority must be between 0 and 1000</source>
        <translation>la priorité doit être entre 0 et 1000</translation>
    </message>
    <message>
        <source>there are no words to say</source>
        <translation>il n’y a pas de mots à dire</translation>
    </message>
    <message>
        <source>the place %1 is not in this house</source>
        <translation>l’endroit %1 n’est pas dans cette maison</translation>
    </message>
    <message>
        <source>there is no skill called %1</source>
        <translation>il n’y a pas de savoir-faire appelé %1</translation>
    </message>
    <message>
        <source>there is no behaviour %1</source>
        <translation>il n’y a pas de comportement %1</translation>
    </message>
    <message>
        <source>there is already a behaviour called %1</source>
        <translation>il y a déjà un comportement appelé %1</translation>
    </message>
    <message>
        <source>the behaviour could not be renamed to %1: %2</source>
        <translation>le comportement n’a pas pu être renommé en %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>the behaviour %1 cannot be used: %2</source>
        <translation>le comportement %1 ne peut pas être utilisé&#xa0;: %2</translation>
    </message>
    <message>
        <source>a behaviour needs a name</source>
        <translation>un comportement a besoin d’un nom</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be saved: %2</source>
        <translation>le comportement %1 n’a pas pu être enregistré&#xa0;: %2</translation>
    </message>
    <message>
        <source>the action</source>
        <translation>faire l’étape</translation>
    </message>
    <message>
        <source>could not %1</source>
        <translation>je n’ai pas pu %1</translation>
    </message>
    <message>
        <source>could not %1: %2</source>
        <translation>je n’ai pas pu %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>part of %1</source>
        <translation>fait partie de %1</translation>
    </message>
    <message>
        <source>skills run each other too deeply (at %1)</source>
        <translation>des savoir-faire se lancent les uns les autres trop profondément (à %1)</translation>
    </message>
    <message>
        <source>skip %1</source>
        <translation>sauter %1</translation>
    </message>
    <message>
        <source>%1 does not hold</source>
        <translation>il n’est pas vrai que %1</translation>
    </message>
    <message>
        <source>the message to %1 could not be kept: %2</source>
        <translation>le message pour %1 n’a pas pu être gardé&#xa0;: %2</translation>
    </message>
    <message>
        <source>it was changed, disabled or deleted</source>
        <translation>il a été modifié, désactivé ou supprimé</translation>
    </message>
    <message>
        <source>%1 no longer holds</source>
        <translation>il n’est plus vrai que %1</translation>
    </message>
    <message>
        <source>%1 (priority %2) has a higher priority</source>
        <translation>%1 (priorité %2) a une priorité plus haute</translation>
    </message>
    <message>
        <source>all its actions are done</source>
        <translation>toutes ses étapes sont faites</translation>
    </message>
    <message>
        <source>it will try again after %1, at %2 at the earliest</source>
        <translation>il réessaiera après %1, à %2 au plus tôt</translation>
    </message>
    <message>
        <source>the skill needs a name</source>
        <translation>le savoir-faire a besoin d’un nom</translation>
    </message>
    <message>
        <source>there is no step in the skill %1</source>
        <translation>il n’y a aucune étape dans le savoir-faire %1</translation>
    </message>
    <message>
        <source> runs </source>
        <translation> lance </translation>
    </message>
    <message>
        <source>, which runs </source>
        <translation>, qui lance </translation>
    </message>
    <message>
        <source>the skill would run itself for ever: %1</source>
        <translation>le savoir-faire se lancerait lui-même sans fin&#xa0;: %1</translation>
    </message>
    <message>
        <source>the skill %1 is used by %2</source>
        <translation>le savoir-faire %1 est utilisé par %2</translation>
    </message>
    <message>
        <source>Lowers the tray when nothing is on it.</source>
        <translation>Baisse le plateau quand il n’y a rien dessus.</translation>
    </message>
    <message>
        <source>Goes to the person and lowers the tray if it is empty.</source>
        <translation>Va vers la personne et baisse le plateau s’il est vide.</translation>
    </message>
    <message>
        <source>Goes to the place %1.</source>
        <translation>Va à l’endroit %1.</translation>
    </message>
    <message>
        <source>there is no time for the reminder</source>
        <translation>il n’y a pas d’heure pour le rappel</translation>
    </message>
    <message>
        <source>the time of the reminder is not a time of day</source>
        <translation>l’heure du rappel n’est pas une heure de la journée</translation>
    </message>
    <message>
        <source>a reminder cannot be at midnight itself: choose 00:01 or later</source>
        <translation>un rappel ne peut pas être exactement à minuit&#xa0;: choisissez 00:01 ou plus tard</translation>
    </message>
    <message>
        <source>there are no words for the robot to say</source>
        <translation>il n’y a pas de mots à dire pour le robot</translation>
    </message>
    <message>
        <source>the robot can say it again after at most 12 hours</source>
        <translation>le robot peut le redire au bout de 12 heures au plus</translation>
    </message>
    <message>
        <source>Every day</source>
        <translation>Tous les jours</translation>
    </message>
    <message>
        <source>On %1</source>
        <translation>Les %1</translation>
    </message>
    <message>
        <source>(no time)</source>
        <translation>(pas d’heure)</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>dire %1</translation>
    </message>
    <message>
        <source>%1 at %2: %3.</source>
        <translation>%1 à %2&#xa0;: %3.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> et </translation>
    </message>
    <message>
        <source>If I have not answered, say it again after %1.</source>
        <translation>Si vous n’avez pas répondu, je le redis après %1.</translation>
    </message>
    <message>
        <source>Re-arms %1 for its next day.</source>
        <translation>Réarme %1 pour le jour suivant.</translation>
    </message>
    <message>
        <source>Says %1 again when it was not answered.</source>
        <translation>Redit %1 quand il n’y a pas eu de réponse.</translation>
    </message>
    <message>
        <source>there is no event to react to</source>
        <translation>il n’y a aucun événement auquel réagir</translation>
    </message>
    <message>
        <source>(no event)</source>
        <translation>(pas d’événement)</translation>
    </message>
    <message>
        <source> while </source>
        <translation> pendant que </translation>
    </message>
    <message>
        <source>Whenever %1: %2.</source>
        <translation>Chaque fois que %1&#xa0;: %2.</translation>
    </message>
    <message>
        <source>Once each time it happens.</source>
        <translation>Une seule fois chaque fois que cela arrive.</translation>
    </message>
    <message>
        <source>there is no condition saying when</source>
        <translation>aucune condition ne dit quand</translation>
    </message>
    <message>
        <source>If %1: %2.</source>
        <translation>Quand %1&#xa0;: %2.</translation>
    </message>
    <message>
        <source>Once each time this becomes true.</source>
        <translation>Une seule fois chaque fois que cela devient vrai.</translation>
    </message>
    <message>
        <source>Re-arms %1 once it is over.</source>
        <translation>Réarme %1 une fois que c’est fini.</translation>
    </message>
    <message>
        <source>Notices each time it happens, for %1.</source>
        <translation>Remarque chaque fois que cela arrive, pour %1.</translation>
    </message>
    <message>
        <source>Repeats %1 every %2.</source>
        <translation>Répète %1 toutes les %2.</translation>
    </message>
    <message>
        <source>there is no condition saying what must last</source>
        <translation>aucune condition ne dit ce qui doit durer</translation>
    </message>
    <message>
        <source>how long it must last is missing</source>
        <translation>il manque combien de temps cela doit durer</translation>
    </message>
    <message>
        <source>how often to repeat cannot be negative</source>
        <translation>la fréquence de répétition ne peut pas être négative</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 depuis plus de %2</translation>
    </message>
    <message>
        <source>, and </source>
        <translation>, et </translation>
    </message>
    <message>
        <source>When %1: %2.</source>
        <translation>Quand %1&#xa0;: %2.</translation>
    </message>
    <message>
        <source>Again every %1 while it is still so.</source>
        <translation>De nouveau toutes les %1 tant que c’est toujours ainsi.</translation>
    </message>
    <message>
        <source>Once each time.</source>
        <translation>Une seule fois à chaque occasion.</translation>
    </message>
    <message>
        <source>there is no condition saying when to start reminding</source>
        <translation>aucune condition ne dit quand commencer à rappeler</translation>
    </message>
    <message>
        <source>there is no condition saying when to stop reminding</source>
        <translation>aucune condition ne dit quand arrêter de rappeler</translation>
    </message>
    <message>
        <source>how often to remind is missing</source>
        <translation>il manque la fréquence des rappels</translation>
    </message>
    <message>
        <source>Again every %1 until %2.</source>
        <translation>De nouveau toutes les %1, jusqu’au moment où %2.</translation>
    </message>
    <message>
        <source>I do not remember the house as far back as %1.</source>
        <translation>Je ne me souviens pas de la maison aussi loin que %1.</translation>
    </message>
    <message>
        <source>%1 has not come yet: choose a time before now (%2).</source>
        <translation>%1 n’est pas encore arrivé&#xa0;: choisissez une heure avant maintenant (%2).</translation>
    </message>
    <message>
        <source>it had not done it yet for this occasion</source>
        <translation>il ne l’avait pas encore fait pour cette occasion</translation>
    </message>
    <message>
        <source>it had already done it for this occasion (it does it again once the occasion is over)</source>
        <translation>il l’avait déjà fait pour cette occasion (il le refait une fois l’occasion passée)</translation>
    </message>
    <message>
        <source>it had already done it for this occasion</source>
        <translation>il l’avait déjà fait pour cette occasion</translation>
    </message>
    <message>
        <source>At %1 everything it waits for was true, so it could run.</source>
        <translation>À %1, tout ce qu’il attend était vrai, il pouvait donc s’exécuter.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>At %1 it did not run because: %2.</source>
        <translation>À %1, il ne s’est pas exécuté parce que&#xa0;: %2.</translation>
    </message>
    <message>
        <source>At %1 you had not taught me %2 yet.</source>
        <translation>À %1, vous ne m’aviez pas encore appris %2.</translation>
    </message>
    <message>
        <source>%1 has no behaviour of its own to look at.</source>
        <translation>%1 n’a pas de comportement propre à examiner.</translation>
    </message>
    <message>
        <source>it was not so that %1</source>
        <translation>ce n’était pas le cas&#xa0;: %1</translation>
    </message>
    <message>
        <source>there is no file name to save to</source>
        <translation>il n’y a pas de nom de fichier où enregistrer</translation>
    </message>
    <message>
        <source>“%1” could not be written (%2). Choose a folder you may write to.</source>
        <translation>«&#xa0;%1&#xa0;» n’a pas pu être écrit (%2). Choisissez un dossier où vous pouvez écrire.</translation>
    </message>
    <message>
        <source>“%1” could not be written completely (%2); nothing was changed.</source>
        <translation>«&#xa0;%1&#xa0;» n’a pas pu être écrit en entier (%2)&#xa0;; rien n’a été changé.</translation>
    </message>
    <message>
        <source>the behaviour&apos;s name</source>
        <translation>le nom du comportement</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1: it is not a place the robot may stand</source>
        <translation>le robot ne peut pas aller à %1&#xa0;: ce n’est pas un endroit où le robot peut se tenir</translation>
    </message>
    <message>
        <source>the skill&apos;s name</source>
        <translation>le nom du savoir-faire</translation>
    </message>
    <message>
        <source>the days of the reminder must be from Monday to Sunday</source>
        <translation>les jours du rappel doivent aller du lundi au dimanche</translation>
    </message>
    <message>
        <source>how long it must last can be at most a year</source>
        <translation>la durée peut être d’un an au plus</translation>
    </message>
    <message>
        <source>how often to repeat can be at most once a year</source>
        <translation>la répétition peut être au plus d’une fois par an</translation>
    </message>
    <message>
        <source>how often to remind can be at most once a year</source>
        <translation>le rappel peut être au plus d’une fois par an</translation>
    </message>
    <message>
        <source>%1 is empty: please type a few words</source>
        <translation>%1 est vide&#xa0;: veuillez écrire quelques mots</translation>
    </message>
    <message>
        <source>%1 is too long (%2 letters): please use at most %3</source>
        <translation>%1 est trop long (%2 lettres)&#xa0;: veuillez en utiliser au plus %3</translation>
    </message>
    <message>
        <source>%1 has a character that cannot be shown (such as a NUL or a control character): please type it again</source>
        <translation>%1 contient un caractère qui ne peut pas être affiché (comme un caractère nul ou de contrôle)&#xa0;: veuillez le retaper</translation>
    </message>
    <message>
        <source>the words to say are too long (%1 letters): please use at most %2</source>
        <translation>les mots à dire sont trop longs (%1 lettres)&#xa0;: veuillez en utiliser au plus %2</translation>
    </message>
    <message>
        <source>the words to say have a character that cannot be said (such as a NUL or a control character): please type them again</source>
        <translation>les mots à dire contiennent un caractère qui ne peut pas être prononcé (comme un caractère nul ou de contrôle)&#xa0;: veuillez les retaper</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its conditions is missing</source>
        <translation>le comportement %1 n’a pas pu être créé : une de ses conditions manque</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its steps is missing</source>
        <translation>le comportement %1 n’a pas pu être créé : une de ses étapes manque</translation>
    </message>
    <message>
        <source>skills may run other skills at most %1 deep, but %2 … goes %3 deep</source>
        <translation>une compétence peut en lancer d’autres sur %1 niveaux au plus, mais %2 … va sur %3 niveaux</translation>
    </message>
    <message>
        <source>there are two skills called %1</source>
        <translation>il y a deux compétences appelées %1</translation>
    </message>
    <message>
        <source>%1 has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type it again</source>
        <translation>%1 contient un caractère invisible ou qui inverse le sens de l’écriture (comme une espace de largeur nulle ou un forçage de droite à gauche) : veuillez le saisir à nouveau</translation>
    </message>
    <message>
        <source>the words to say have an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type them again</source>
        <translation>les mots à dire contiennent un caractère invisible ou qui inverse le sens de l’écriture (comme une espace de largeur nulle ou un forçage de droite à gauche) : veuillez les saisir à nouveau</translation>
    </message>
    <message>
        <source>“%1” is being tested</source>
        <translation>«&#xa0;%1&#xa0;» est en cours d’essai</translation>
    </message>
    <message>
        <source>the sensor %1</source>
        <translation>le capteur %1</translation>
    </message>
    <message>
        <source>the place %1</source>
        <translation>l’endroit %1</translation>
    </message>
    <message>
        <source>the room %1</source>
        <translation>la pièce %1</translation>
    </message>
    <message>
        <source>the skill %1</source>
        <translation>le savoir-faire %1</translation>
    </message>
    <message>
        <source>%1 (used by %2)</source>
        <translation>%1 (utilisé par %2)</translation>
    </message>
    <message>
        <source>it failed</source>
        <translation>cela a échoué</translation>
    </message>
    <message>
        <source>OK, I&apos;ve done it</source>
        <translation>D&apos;accord, c&apos;est fait</translation>
    </message>
    <message>
        <source>Not now</source>
        <translation>Pas maintenant</translation>
    </message>
    <message>
        <source>Does not say %1 again: it was answered “%2”.</source>
        <translation>Ne redit pas %1 : la réponse a été « %2 ».</translation>
    </message>
    <message>
        <source>Notes the answer “%1” to %2: it is said again as taught.</source>
        <translation>Note la réponse « %1 » à %2 : il sera redit comme appris.</translation>
    </message>
</context>
<context>
    <name>ts::Conditions</name>
    <message>
        <source>“%1”</source>
        <comment>quotation marks around a name or words</comment>
        <translation>«&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>%1 has been %2 for more than %3</source>
        <translation>%1 est %2 depuis plus de %3</translation>
    </message>
    <message>
        <source>either %1</source>
        <translation>soit %1</translation>
    </message>
    <message>
        <source>, or </source>
        <translation>, soit </translation>
    </message>
    <message>
        <source>%1 is not %2</source>
        <translation>%1 n’est pas %2</translation>
    </message>
    <message>
        <source>it is not so that %1</source>
        <translation>il n’est pas vrai que %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>not %1</source>
        <translation>différent de %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>supérieur à %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>inférieur à %1</translation>
    </message>
    <message>
        <source>%1 is %2</source>
        <translation>%1 est %2</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>la personne</translation>
    </message>
    <message>
        <source>not </source>
        <translation>en dehors de </translation>
    </message>
    <message>
        <source>the morning</source>
        <translation>le matin</translation>
    </message>
    <message>
        <source>the afternoon</source>
        <translation>l’après-midi</translation>
    </message>
    <message>
        <source>the evening</source>
        <translation>le soir</translation>
    </message>
    <message>
        <source>night</source>
        <translation>la nuit</translation>
    </message>
    <message>
        <source>it is %1</source>
        <translation>il est %1</translation>
    </message>
    <message>
        <source>it is after %1</source>
        <translation>il est plus de %1</translation>
    </message>
    <message>
        <source>it is before %1</source>
        <translation>il est moins de %1</translation>
    </message>
    <message>
        <source>it is between %1 and %2</source>
        <translation>il est entre %1 et %2</translation>
    </message>
    <message>
        <source>it is %1 (%2 to %3)</source>
        <translation>c’est %1 (de %2 à %3)</translation>
    </message>
    <message>
        <source>it is a %1</source>
        <translation>c’est un %1</translation>
    </message>
    <message>
        <source>it is a %1 or %2</source>
        <translation>c’est un %1 ou %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>it is any day from %1</source>
        <translation>c’est n’importe quel jour à partir du %1</translation>
    </message>
    <message>
        <source>it is one of every %1 days, counting from %2</source>
        <translation>c’est un jour sur %1, à compter du %2</translation>
    </message>
    <message>
        <source>the robot</source>
        <translation>le robot</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>dans la pièce %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>à l’endroit %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray</source>
        <translation>le plateau du robot</translation>
    </message>
    <message>
        <source>raised</source>
        <comment>the tray</comment>
        <translation>levé</translation>
    </message>
    <message>
        <source>lowered</source>
        <comment>the tray</comment>
        <translation>baissé</translation>
    </message>
    <message>
        <source>full</source>
        <comment>the tray</comment>
        <translation>plein</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>the tray</comment>
        <translation>vide</translation>
    </message>
    <message>
        <source>%1 was %2 within the last %3</source>
        <translation>%1 était %2 il y a moins de %3</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>nulle part</translation>
    </message>
    <message>
        <source>on the tray</source>
        <translation>sur le plateau</translation>
    </message>
    <message>
        <source>with the person</source>
        <translation>chez la personne</translation>
    </message>
</context>
<context>
    <name>ts::Learning</name>
    <message>
        <source>The saved model is damaged: its sensors do not match its rules.</source>
        <translation>Le modèle enregistré est abîmé&#xa0;: ses capteurs ne correspondent pas à ses règles.</translation>
    </message>
    <message>
        <source>That activity no longer exists.</source>
        <translation>Cette activité n’existe plus.</translation>
    </message>
    <message>
        <source>Nothing has been recorded yet. Please show me &quot;%1&quot; first.</source>
        <translation>Rien n’a encore été enregistré. Veuillez d’abord me montrer «&#xa0;%1&#xa0;».</translation>
    </message>
    <message>
        <source>There is no recording of &quot;%1&quot; yet. Please show it to me first.</source>
        <translation>Il n’y a pas encore d’enregistrement de «&#xa0;%1&#xa0;». Veuillez d’abord me le montrer.</translation>
    </message>
    <message>
        <source>Everything recorded so far is &quot;%1&quot;, so there is nothing to tell it apart from. Please also record what you are NOT doing, or another activity.</source>
        <translation>Tout ce qui a été enregistré jusqu’ici est «&#xa0;%1&#xa0;», il n’y a donc rien dont le distinguer. Veuillez aussi enregistrer ce que vous ne faites PAS, ou une autre activité.</translation>
    </message>
    <message>
        <source>This activity has not been learnt yet.</source>
        <translation>Cette activité n’a pas encore été apprise.</translation>
    </message>
    <message>
        <source>The saved model is damaged and cannot be read; please train it again.</source>
        <translation>Le modèle enregistré est abîmé et ne peut pas être lu&#xa0;; veuillez appuyer de nouveau sur «&#xa0;Apprendre&#xa0;».</translation>
    </message>
    <message>
        <source>Please give the activity a name, such as &quot;Preparing food&quot;.</source>
        <translation>Veuillez donner un nom à l’activité, comme «&#xa0;Préparer à manger&#xa0;».</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot;. Please choose another name.</source>
        <translation>Il y a déjà une activité appelée «&#xa0;%1&#xa0;». Veuillez choisir un autre nom.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is already the name of a sensor. Please choose another name.</source>
        <translation>«&#xa0;%1&#xa0;» est déjà le nom d’un capteur. Veuillez choisir un autre nom.</translation>
    </message>
    <message>
        <source>The activity to put &quot;%1&quot; inside no longer exists.</source>
        <translation>L’activité dans laquelle mettre «&#xa0;%1&#xa0;» n’existe plus.</translation>
    </message>
    <message>
        <source>Activities can be nested only three levels deep; &quot;%1&quot; would be a fourth level.</source>
        <translation>Les activités ne peuvent s’emboîter que sur trois niveaux&#xa0;; «&#xa0;%1&#xa0;» serait un quatrième niveau.</translation>
    </message>
    <message>
        <source>There is no room for another activity; please delete one you no longer need.</source>
        <translation>Il n’y a plus de place pour une autre activité&#xa0;; veuillez en supprimer une dont vous n’avez plus besoin.</translation>
    </message>
    <message>
        <source>A recording is already running; finish it first.</source>
        <translation>Un enregistrement est déjà en cours&#xa0;; terminez-le d’abord.</translation>
    </message>
    <message>
        <source>What I am not doing</source>
        <translation>Ce que je ne fais pas</translation>
    </message>
    <message>
        <source>Start showing me the main activity first.</source>
        <translation>Commencez d’abord à me montrer l’activité principale.</translation>
    </message>
    <message>
        <source>A recording of what you are not doing cannot have a sub-activity.</source>
        <translation>Un enregistrement de ce que vous ne faites pas ne peut pas avoir de sous-activité.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot; that is not part of &quot;%2&quot;. Please choose another name.</source>
        <translation>Il y a déjà une activité appelée «&#xa0;%1&#xa0;» qui ne fait pas partie de «&#xa0;%2&#xa0;». Veuillez choisir un autre nom.</translation>
    </message>
    <message>
        <source>Nothing is being recorded.</source>
        <translation>Rien n’est en cours d’enregistrement.</translation>
    </message>
    <message>
        <source>Nothing was recorded: the recording ended before any moment was stored. Please start again and carry on for a little while.</source>
        <translation>Rien n’a été enregistré&#xa0;: l’enregistrement s’est arrêté avant qu’un seul instant soit conservé. Veuillez recommencer et continuer un petit moment.</translation>
    </message>
    <message>
        <source>Please give the recording a name.</source>
        <translation>Veuillez donner un nom à l’enregistrement.</translation>
    </message>
    <message>
        <source>That recording no longer exists.</source>
        <translation>Cet enregistrement n’existe plus.</translation>
    </message>
    <message>
        <source>This recording is still running; finish it first.</source>
        <translation>Cet enregistrement est toujours en cours&#xa0;; terminez-le d’abord.</translation>
    </message>
    <message>
        <source>ALWAYS %1 [%2%]</source>
        <comment>a rule without conditions</comment>
        <translation>TOUJOURS %1 [%2&#xa0;%]</translation>
    </message>
    <message>
        <source>IF %1 THEN %2 [%3%]</source>
        <comment>a learnt rule</comment>
        <translation>SI %1 ALORS %2 [%3&#xa0;%]</translation>
    </message>
    <message>
        <source> AND </source>
        <comment>between the conditions of a rule</comment>
        <translation> ET </translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Ce nom est trop long (%1 lettres). Veuillez utiliser quelques mots, au plus %2 lettres.</translation>
    </message>
    <message>
        <source>That name has a character that cannot be shown (such as a NUL or a control character). Please type it again.</source>
        <translation>Ce nom contient un caractère qui ne peut pas être affiché (comme un caractère nul ou de contrôle). Veuillez le retaper.</translation>
    </message>
    <message>
        <source>That name has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override). Please type it again.</source>
        <translation>Ce nom contient un caractère invisible ou qui inverse le sens de l’écriture (comme une espace de largeur nulle ou un forçage de droite à gauche). Veuillez le saisir à nouveau.</translation>
    </message>
    <message>
        <source>not %1</source>
        <comment>the other class of an activity&apos;s model: not that activity</comment>
        <translation>pas %1</translation>
    </message>
    <message>
        <source>OTHERWISE %1 [%2%]</source>
        <comment>when no learnt rule fits</comment>
        <translation>SINON %1 [%2&#xa0;%]</translation>
    </message>
    <message>
        <source>The check was stopped.</source>
        <translation>La vérification a été arrêtée.</translation>
    </message>
    <message>
        <source>“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I can check myself on one demonstration while learning from the others.</source>
        <translation>«&#xa0;%1&#xa0;»&#xa0;: je ne peux pas encore dire si je le reconnais bien. Montrez-le-moi encore une fois&#xa0;: je pourrai alors me vérifier sur une démonstration en apprenant des autres.</translation>
    </message>
    <message>
        <source>I recognised it every time on what you showed me.</source>
        <translation>Je l’ai reconnu à chaque fois dans ce que vous m’avez montré.</translation>
    </message>
    <message>
        <source>I did not recognise it on what you showed me. Please show me more of it.</source>
        <translation>Je ne l’ai pas reconnu dans ce que vous m’avez montré. Montrez-m’en davantage, s’il vous plaît.</translation>
    </message>
    <message>
        <source>I hardly ever recognised it on what you showed me. Please show me more of it.</source>
        <translation>Je ne l’ai presque jamais reconnu dans ce que vous m’avez montré. Montrez-m’en davantage, s’il vous plaît.</translation>
    </message>
    <message>
        <source>I recognised it nearly every time on what you showed me.</source>
        <translation>Je l’ai reconnu presque à chaque fois dans ce que vous m’avez montré.</translation>
    </message>
    <message>
        <source>I recognised it 1 time in 10 on what you showed me.</source>
        <translation>Je l’ai reconnu 1 fois sur 10 dans ce que vous m’avez montré.</translation>
    </message>
    <message>
        <source>I recognised it %1 times in 10 on what you showed me.</source>
        <translation>Je l’ai reconnu %1 fois sur 10 dans ce que vous m’avez montré.</translation>
    </message>
    <message>
        <source>I often confuse it with “%1”.</source>
        <translation>Je le confonds souvent avec «&#xa0;%1&#xa0;».</translation>
    </message>
    <message>
        <source>I also thought it was happening 1 time in 10 when you were doing something else.</source>
        <translation>J’ai aussi cru qu’il avait lieu 1 fois sur 10 alors que vous faisiez autre chose.</translation>
    </message>
    <message>
        <source>I also thought it was happening %1 times in 10 when you were doing something else.</source>
        <translation>J’ai aussi cru qu’il avait lieu %1 fois sur 10 alors que vous faisiez autre chose.</translation>
    </message>
    <message>
        <source>“%1”: %2</source>
        <translation>«&#xa0;%1&#xa0;»&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>ts::Planning</name>
    <message>
        <source>I was already at the ?destination</source>
        <translation>j’étais déjà à ?destination</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are beside it</source>
        <translation>mon bras ne peut pas prendre ?object, et vous êtes à côté</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are in the room where it is</source>
        <translation>mon bras ne peut pas prendre ?object, et vous êtes dans la même pièce</translation>
    </message>
    <message>
        <source>my arm cannot put the ?object down, so you take it from my tray at the ?destination</source>
        <translation>mon bras ne peut pas poser ?object : vous prenez ?object sur mon plateau à ?destination</translation>
    </message>
    <message>
        <source>my tray was full</source>
        <translation>mon plateau était plein</translation>
    </message>
    <message>
        <source>nothing I can pick up is left at the ?surface</source>
        <translation>il ne reste rien que je puisse prendre à ?surface</translation>
    </message>
    <message>
        <source>the ?object can wait for you at the ?table</source>
        <translation>?object peut vous attendre à ?table</translation>
    </message>
    <message>
        <source>the ?object goes to the ?destination</source>
        <translation>?object va à ?destination</translation>
    </message>
    <message>
        <source>the ?object is already at the ?destination</source>
        <translation>?object est déjà à ?destination</translation>
    </message>
    <message>
        <source>the ?object is to be carried to the ?table on my tray</source>
        <translation>?object est à porter jusqu’à ?table sur mon plateau</translation>
    </message>
    <message>
        <source>the ?object was already on my tray</source>
        <translation>?object était déjà sur mon plateau</translation>
    </message>
    <message>
        <source>the ?object was at the ?place</source>
        <translation>?object était à ?place</translation>
    </message>
    <message>
        <source>the ?object was here at the ?place</source>
        <translation>?object était ici, à ?place</translation>
    </message>
    <message>
        <source>the ?object was on my tray</source>
        <translation>?object était sur mon plateau</translation>
    </message>
    <message>
        <source>the ?object was still at the ?surface</source>
        <translation>?object était encore à ?surface</translation>
    </message>
    <message>
        <source>you already have the ?object</source>
        <translation>vous avez déjà ?object</translation>
    </message>
    <message>
        <source>you asked for the ?object and you are here</source>
        <translation>vous avez demandé ?object et vous êtes ici</translation>
    </message>
    <message>
        <source>you asked for the ?object at the ?destination</source>
        <translation>vous avez demandé ?object à ?destination</translation>
    </message>
    <message>
        <source>you asked for the ?object</source>
        <translation>vous avez demandé ?object</translation>
    </message>
    <message>
        <source>I cannot carry the ?object to the ?table</source>
        <translation>je ne peux pas porter ?object jusqu’à ?table</translation>
    </message>
    <message>
        <source>I cannot clear the ?surface</source>
        <translation>je ne peux pas débarrasser ?surface</translation>
    </message>
    <message>
        <source>I cannot hand you the ?object</source>
        <translation>je ne peux pas vous tendre ?object</translation>
    </message>
    <message>
        <source>I cannot put the ?object at the ?destination</source>
        <translation>je ne peux pas poser ?object à ?destination</translation>
    </message>
    <message>
        <source>I cannot take the ?object to the ?destination</source>
        <translation>je ne peux pas emporter ?object jusqu’à ?destination</translation>
    </message>
    <message>
        <source>the ?object is not anywhere I can reach</source>
        <translation>?object n’est nulle part où je peux aller</translation>
    </message>
</context>
<context>
    <name>ts::Simulation</name>
    <message>
        <source>Sensor %1 is not something that can be switched.</source>
        <translation>Le capteur %1 n’est pas quelque chose qu’on peut allumer ou éteindre.</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>debout</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>en train de marcher</translation>
    </message>
    <message>
        <source>sitting</source>
        <translation>assis</translation>
    </message>
    <message>
        <source>lying down</source>
        <translation>allongé</translation>
    </message>
    <message>
        <source>The person cannot get to %1: it is inside a wall or furniture.</source>
        <translation>La personne ne peut pas aller à %1&#xa0;: c’est dans un mur ou un meuble.</translation>
    </message>
    <message>
        <source>The person cannot get to %1 from where they are.</source>
        <translation>La personne ne peut pas aller à %1 depuis là où elle est.</translation>
    </message>
    <message>
        <source>A new movement replaced it.</source>
        <translation>Un nouveau déplacement l’a remplacé.</translation>
    </message>
    <message>
        <source>A new tray command replaced it.</source>
        <translation>Une nouvelle commande du plateau l’a remplacée.</translation>
    </message>
    <message>
        <source>The robot started saying something else.</source>
        <translation>Le robot a commencé à dire autre chose.</translation>
    </message>
    <message>
        <source>There is nothing to say.</source>
        <translation>Il n’y a rien à dire.</translation>
    </message>
    <message>
        <source>There is no such command.</source>
        <translation>Cette commande n’existe pas.</translation>
    </message>
    <message>
        <source>It was cancelled.</source>
        <translation>Cela a été annulé.</translation>
    </message>
    <message>
        <source>There is no place %1 in this house.</source>
        <translation>Il n’y a pas d’endroit %1 dans cette maison.</translation>
    </message>
    <message>
        <source>The robot cannot go to “%1”: it is a place for the person only.</source>
        <translation>Le robot ne peut pas aller à «&#xa0;%1&#xa0;»&#xa0;: c’est un endroit réservé à la personne.</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>la personne</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time: the way was blocked.</source>
        <translation>Le robot n’a pas pu atteindre %1 à temps&#xa0;: le chemin était bloqué.</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time.</source>
        <translation>Le robot n’a pas pu atteindre %1 à temps.</translation>
    </message>
    <message>
        <source>it is too close to furniture or a wall for the robot to stand there</source>
        <translation>c’est trop près d’un meuble ou d’un mur pour que le robot puisse s’y tenir</translation>
    </message>
    <message>
        <source>the robot is stuck where it is</source>
        <translation>le robot est coincé là où il est</translation>
    </message>
    <message>
        <source>there is no way there wide enough for the robot</source>
        <translation>il n’y a pas de passage assez large pour le robot</translation>
    </message>
    <message>
        <source>The robot cannot reach %1: %2.</source>
        <translation>Le robot ne peut pas atteindre %1&#xa0;: %2.</translation>
    </message>
    <message>
        <source>Speaking</source>
        <translation>Parle</translation>
    </message>
    <message>
        <source>Waiting for something to do</source>
        <translation>Attend quelque chose à faire</translation>
    </message>
    <message>
        <source>Waiting: the way to %1 is blocked</source>
        <translation>Attend&#xa0;: le chemin vers %1 est bloqué</translation>
    </message>
    <message>
        <source>Turning to face the person</source>
        <translation>Se tourne vers la personne</translation>
    </message>
    <message>
        <source>Arriving at %1</source>
        <translation>Arrive à %1</translation>
    </message>
    <message>
        <source>Coming to the person</source>
        <translation>Vient vers la personne</translation>
    </message>
    <message>
        <source>Going to %1</source>
        <translation>Va à %1</translation>
    </message>
    <message>
        <source>There is nothing to switch there.</source>
        <translation>Il n’y a rien à allumer ou éteindre ici.</translation>
    </message>
    <message>
        <source>This robot cannot ask questions.</source>
        <translation>Ce robot ne peut pas poser de questions.</translation>
    </message>
    <message>
        <source>The robot started another movement.</source>
        <translation>Le robot a commencé un autre mouvement.</translation>
    </message>
    <message>
        <source>The robot asked something else.</source>
        <translation>Le robot a demandé autre chose.</translation>
    </message>
    <message>
        <source>This is not a signal.</source>
        <translation>Ce n’est pas un signal.</translation>
    </message>
    <message>
        <source>The robot is not asking anything.</source>
        <translation>Le robot ne demande rien.</translation>
    </message>
    <message>
        <source>There is no answer %1: the robot offers %2.</source>
        <translation>Il n’y a pas de réponse %1 : le robot en propose %2.</translation>
    </message>
    <message>
        <source>This is the real house: I only show its things. Switch the %1 itself.</source>
        <translation>C’est la vraie maison : je ne fais que montrer ses objets. Allumez ou éteignez %1 vous-même.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot sit them down.</source>
        <translation>C’est la vraie maison : la personne n’est pas simulée, je ne peux donc pas la faire asseoir.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot walk them.</source>
        <translation>C’est la vraie maison : la personne n’est pas simulée, je ne peux donc pas la faire marcher.</translation>
    </message>
    <message>
        <source>it is on my tray</source>
        <translation>il est sur mon plateau</translation>
    </message>
    <message>
        <source>you have it</source>
        <translation>vous l&apos;avez</translation>
    </message>
    <message>
        <source>it is at the %1</source>
        <translation>il est à %1</translation>
    </message>
    <message>
        <source>nobody knows where it is</source>
        <translation>personne ne sait où il est</translation>
    </message>
    <message>
        <source>there is no such object in the house</source>
        <translation>il n&apos;y a pas un tel objet dans la maison</translation>
    </message>
    <message>
        <source>my arm cannot pick up the %1</source>
        <translation>mon bras ne peut pas saisir %1</translation>
    </message>
    <message>
        <source>the %1 is not here: %2</source>
        <translation>%1 n&apos;est pas ici : %2</translation>
    </message>
    <message>
        <source>my tray is full</source>
        <translation>mon plateau est plein</translation>
    </message>
    <message>
        <source>the %1 is not on my tray</source>
        <translation>%1 n&apos;est pas sur mon plateau</translation>
    </message>
    <message>
        <source>I am not at a place where I can put it down</source>
        <translation>je ne suis pas à un endroit où je peux le poser</translation>
    </message>
    <message>
        <source>my arm cannot lift the %1 off the tray</source>
        <translation>mon bras ne peut pas enlever %1 du plateau</translation>
    </message>
    <message>
        <source>Here is the %1.</source>
        <translation>Voici %1.</translation>
    </message>
    <message>
        <source>Please put the %1 on my tray.</source>
        <translation>Posez %1 sur mon plateau, s&apos;il vous plaît.</translation>
    </message>
    <message>
        <source>you did not take the %1</source>
        <translation>vous n&apos;avez pas pris %1</translation>
    </message>
    <message>
        <source>nobody put the %1 on my tray</source>
        <translation>personne n&apos;a posé %1 sur mon plateau</translation>
    </message>
    <message>
        <source>there is no object %1 in the house</source>
        <translation>il n&apos;y a pas d&apos;objet %1 dans la maison</translation>
    </message>
    <message>
        <source>you already hold the %1</source>
        <translation>vous tenez déjà %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray is full</source>
        <translation>le plateau du robot est plein</translation>
    </message>
    <message>
        <source>there is no place %1 in the house</source>
        <translation>il n&apos;y a pas d&apos;endroit %1 dans la maison</translation>
    </message>
    <message>
        <source>On my screen:</source>
        <translation>Sur mon écran :</translation>
    </message>
    <message>
        <source>%1 is not holding anything.</source>
        <translation>%1 ne tient rien.</translation>
    </message>
    <message>
        <source>Things can be put down on a table, a worktop, a desk or a shelf.</source>
        <translation>On peut poser les choses sur une table, un plan de travail, un bureau ou une étagère.</translation>
    </message>
    <message>
        <source>This robot has no arm for objects.</source>
        <translation>Ce robot n&apos;a pas de bras pour les objets.</translation>
    </message>
</context>
<context>
    <name>ts::Skills</name>
    <message>
        <source>come to me</source>
        <translation>venir vers vous</translation>
    </message>
    <message>
        <source>lower the tray if it is empty</source>
        <translation>baisser le plateau s’il est vide</translation>
    </message>
</context>
<context>
    <name>ts::Store</name>
    <message>
        <source>removing the oldest pictures of the history</source>
        <translation>suppression des plus anciennes images de l&apos;historique</translation>
    </message>
    <message>
        <source>noting whether the message to %1 was delivered</source>
        <translation>enregistrement de la remise du message à %1</translation>
    </message>
    <message>
        <source>writing the history</source>
        <translation>écriture de l&apos;historique</translation>
    </message>
    <message>
        <source>removing an activity made for a recording that did not start</source>
        <translation>suppression d&apos;une activité créée pour un enregistrement qui n&apos;a pas commencé</translation>
    </message>
    <message>
        <source>removing an empty recording</source>
        <translation>suppression d&apos;un enregistrement vide</translation>
    </message>
    <message>
        <source>removing an activity made for an empty recording</source>
        <translation>suppression d&apos;une activité créée pour un enregistrement vide</translation>
    </message>
    <message>
        <source>recording what the person shows</source>
        <translation>enregistrement de ce que la personne montre</translation>
    </message>
    <message>
        <source>saving sensor %1</source>
        <translation>enregistrement du capteur %1</translation>
    </message>
    <message>
        <source>loading the behaviours again</source>
        <translation>rechargement des comportements</translation>
    </message>
    <message>
        <source>saving the house&apos;s time</source>
        <translation>enregistrement de l&apos;heure de la maison</translation>
    </message>
    <message>
        <source>recognising the activities</source>
        <translation>reconnaissance des activités</translation>
    </message>
    <message>
        <source>preparing the database</source>
        <translation>préparation de la base de données</translation>
    </message>
    <message>
        <source>undoing a change that failed</source>
        <translation>annulation d&apos;une modification qui a échoué</translation>
    </message>
    <message>
        <source>thinning the old sensor log</source>
        <translation>allègement de l&apos;ancien journal des capteurs</translation>
    </message>
    <message>
        <source>saving the sensor changes that waited for a busy database</source>
        <translation>enregistrement des changements de capteurs qui attendaient une base de données occupée</translation>
    </message>
    <message>
        <source>reading the sensors again after a change was undone</source>
        <translation>relecture des capteurs après l&apos;annulation d&apos;une modification</translation>
    </message>
    <message>
        <source>switching off the appliances whose time is up</source>
        <translation>extinction des appareils dont le temps est écoulé</translation>
    </message>
    <message>
        <source>The house&apos;s places could not be read: %1</source>
        <translation>Les lieux de la maison n&apos;ont pas pu être lus : %1</translation>
    </message>
    <message>
        <source>The house&apos;s sensors could not be read: %1</source>
        <translation>Les capteurs de la maison n&apos;ont pas pu être lus : %1</translation>
    </message>
    <message>
        <source>sending sensor %1 to the home&apos;s broker</source>
        <translation>envoi du capteur %1 au serveur MQTT de la maison</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is going offline</source>
        <translation>annonce au serveur MQTT que la maison se déconnecte</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is online</source>
        <translation>annonce au serveur MQTT que la maison est connectée</translation>
    </message>
    <message>
        <source>telling the robot to stop</source>
        <translation>demande au robot de s&apos;arrêter</translation>
    </message>
    <message>
        <source>passing on the robot&apos;s command</source>
        <translation>transmission de la commande du robot</translation>
    </message>
</context>
<context>
    <name>ts::Time</name>
    <message>
        <source>Monday</source>
        <translation>lundi</translation>
    </message>
    <message>
        <source>Tuesday</source>
        <translation>mardi</translation>
    </message>
    <message>
        <source>Wednesday</source>
        <translation>mercredi</translation>
    </message>
    <message>
        <source>Thursday</source>
        <translation>jeudi</translation>
    </message>
    <message>
        <source>Friday</source>
        <translation>vendredi</translation>
    </message>
    <message>
        <source>Saturday</source>
        <translation>samedi</translation>
    </message>
    <message>
        <source>Sunday</source>
        <translation>dimanche</translation>
    </message>
    <message>
        <source>Mondays</source>
        <translation>lundis</translation>
    </message>
    <message>
        <source>Tuesdays</source>
        <translation>mardis</translation>
    </message>
    <message>
        <source>Wednesdays</source>
        <translation>mercredis</translation>
    </message>
    <message>
        <source>Thursdays</source>
        <translation>jeudis</translation>
    </message>
    <message>
        <source>Fridays</source>
        <translation>vendredis</translation>
    </message>
    <message>
        <source>Saturdays</source>
        <translation>samedis</translation>
    </message>
    <message>
        <source>Sundays</source>
        <translation>dimanches</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 et %2</translation>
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
        <translation>%1 secondes</translation>
    </message>
    <message>
        <source>1 minute</source>
        <translation>1 minute</translation>
    </message>
    <message>
        <source>%1 minutes</source>
        <translation>%1 minutes</translation>
    </message>
    <message>
        <source>1 hour</source>
        <translation>1 heure</translation>
    </message>
    <message>
        <source>%1 hours</source>
        <translation>%1 heures</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 jour</translation>
    </message>
    <message>
        <source>%1 days</source>
        <translation>%1 jours</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>hours and minutes: 2 hours 30 minutes</comment>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>This house was last run until %1, later than the start, %2: time has moved backwards, so what happened after %2 is ignored.</source>
        <translation>Cette maison a fonctionné jusqu’au %1, plus tard que le début, %2&#xa0;: le temps a reculé, donc ce qui s’est passé après %2 est ignoré.</translation>
    </message>
</context>
<context>
    <name>ts::Values</name>
    <message>
        <source>On</source>
        <translation>en marche</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>à l’arrêt</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>ouvert</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>fermé</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>occupé</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>libre</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>en marche</translation>
    </message>
    <message>
        <source>Flushing</source>
        <translation>tirée</translation>
    </message>
    <message>
        <source>Ringing</source>
        <translation>en train de sonner</translation>
    </message>
    <message>
        <source>Raised</source>
        <translation>levé</translation>
    </message>
    <message>
        <source>Lowered</source>
        <translation>baissé</translation>
    </message>
    <message>
        <source>Full</source>
        <translation>plein</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>vide</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <source>No</source>
        <translation>non</translation>
    </message>
    <message>
        <source>True</source>
        <translation>vrai</translation>
    </message>
    <message>
        <source>False</source>
        <translation>faux</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourFiles</name>
    <message>
        <source>The behaviours could not be exported: %1</source>
        <translation>Les comportements n’ont pas pu être exportés : %1</translation>
    </message>
    <message>
        <source>The behaviours could not be written to %1: %2</source>
        <translation>Les comportements n’ont pas pu être écrits dans %1 : %2</translation>
    </message>
    <message>
        <source>The behaviours were saved in %1.</source>
        <translation>Les comportements ont été enregistrés dans %1.</translation>
    </message>
    <message>
        <source>Nothing was imported: %1</source>
        <translation>Rien n’a été importé : %1</translation>
    </message>
    <message>
        <source>Nothing was imported: this house lacks what these behaviours use:
%1</source>
        <translation>Rien n’a été importé : il manque à cette maison ce que ces comportements utilisent :
%1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n behaviour(s) and skill(s) from %1.</source>
        <translation>
            <numerusform>%n comportement ou savoir-faire importé de %1.</numerusform>
            <numerusform>%n comportements et savoir-faire importés de %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation>Activé&#xa0;: je le fais. Cliquez pour le désactiver.</translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation>Désactivé&#xa0;: je ne le fais pas en ce moment. Cliquez pour l’activer.</translation>
    </message>
    <message>
        <source>on</source>
        <translation>activé</translation>
    </message>
    <message>
        <source>off</source>
        <translation>désactivé</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Activé</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>What I do</source>
        <translation>Ce que je fais</translation>
    </message>
    <message>
        <source>I cannot use this behaviour any more: %1</source>
        <translation>Je ne peux plus utiliser ce comportement : %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation>Ce qu’on m’a appris</translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation>On ne m’a encore rien appris. Appuyez sur «&#xa0;Apprenez-moi quelque chose de nouveau&#xa0;» pour commencer.</translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation>Mo&amp;difier</translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation>Ouvrir le comportement choisi pour le modifier</translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation>&amp;Tester maintenant</translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation>Je fais le comportement choisi tout de suite, dans la maison, pour que vous puissiez regarder</translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation>Ou&amp;blier</translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation>J’arrête de faire le comportement choisi et je l’oublie</translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation>L’oublier&#xa0;?</translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation>Dois-je oublier «&#xa0;%1&#xa0;»&#xa0;? Je ne le ferai plus, et il ne pourra pas être récupéré.</translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation>J’ai oublié «&#xa0;%1&#xa0;».</translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation>Regardez la maison&#xa0;: je fais «&#xa0;%1&#xa0;» maintenant.</translation>
    </message>
    <message>
        <source>Only when you tell me (s&amp;kills):</source>
        <translation>Seulement quand vous me le dites (&amp;compétences) :</translation>
    </message>
    <message>
        <source>What I do only when you tell me</source>
        <translation>Ce que je fais seulement quand vous me le dites</translation>
    </message>
    <message>
        <source>D&amp;o it now</source>
        <translation>Le faire &amp;maintenant</translation>
    </message>
    <message>
        <source>I do the selected skill now, in the house, so you can watch</source>
        <translation>Je fais maintenant la compétence choisie, dans la maison, pour que vous puissiez regarder</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, puis </translation>
    </message>
    <message>
        <source>First choose, in the list, what I should do.</source>
        <translation>Choisissez d&apos;abord dans la liste ce que je dois faire.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation>ou %1</translation>
    </message>
    <message>
        <source>and %1</source>
        <translation>et %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation>pas encore appris</translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation>%1 %&#xa0;: oui, je pense que vous faites cela</translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation>%1 %&#xa0;: je ne pense pas que vous fassiez cela</translation>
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
        <translation>À quel point j’étais sûr ces dernières minutes</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation>il y a 1 minute</translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation>il y a %1 minutes</translation>
    </message>
    <message>
        <source>now</source>
        <translation>maintenant</translation>
    </message>
</context>
<context>
    <name>ts::gui::DiaryPanel</name>
    <message>
        <source>At this time (a reminder)</source>
        <translation>À cette heure (un rappel)</translation>
    </message>
    <message>
        <source>After this time</source>
        <translation>Après cette heure</translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation>Avant cette heure</translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation>Entre deux heures</translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation>Le matin</translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation>L’après-midi</translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation>Le soir</translation>
    </message>
    <message>
        <source>At night</source>
        <translation>La nuit</translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation>Seulement certains jours</translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation>par exemple 17:00 ou 9:30</translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation>Écrivez une heure comme 17:00, 9:30 ou 12:30</translation>
    </message>
    <message>
        <source>and</source>
        <translation>et</translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation>par exemple 18:00</translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation>ne pas rappeler</translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation>Si vous n’avez pas répondu, je le redis après ce temps</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Q&amp;uand&#xa0;:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>&amp;Heure&#xa0;:</translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation>Les jours suivants
(aucun coché&#xa0;: tous les jours)&#xa0;:</translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation>Rappeler de nou&amp;veau après&#xa0;:</translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation>Veuillez écrire l’heure, par exemple 17:00 ou 9:30.</translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation>L’heure «&#xa0;%1&#xa0;» n’existe pas. Veuillez l’écrire comme 17:00, 9:30 ou 12:30.</translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation>Les deux heures sont les mêmes. Veuillez donner une heure de début et une heure de fin plus tardive.</translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation>Veuillez cocher les jours.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DoingPanel</name>
    <message>
        <source>When I &amp;see you:</source>
        <translation>Quand je vous &amp;vois&#xa0;:</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation>Vous ne m’avez encore rien montré de ce que vous faites. Utilisez «&#xa0;Montrez-moi&#xa0;» dans la fenêtre principale pour me montrer, par exemple, comment vous préparez à manger&#xa0;; cela apparaîtra ensuite ici.</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>«&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation>Vous ne m’avez encore rien montré de ce que vous faites, je ne peux donc pas l’attendre.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation>Dire&#xa0;: %1</translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation>Nouveau comportement</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation>Apprenez-moi d’abord au moins une chose à faire.</translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation>Dites-moi quand le faire, ou choisissez «&#xa0;Uniquement sur demande&#xa0;».</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation>Un rappel à une heure précise ne peut pas encore être combiné avec d’autres conditions. Retirez les autres conditions, ou apprenez-les-moi comme un comportement à part.</translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation>Un rappel a besoin de mots à dire. Revenez en arrière et ajoutez une étape «&#xa0;Dire quelque chose&#xa0;».</translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation>Dans un rappel, je dis les mots en dernier. Revenez en arrière et placez l’étape «&#xa0;Dire&#xa0;» à la fin.</translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation>Des conditions reliées par «&#xa0;ou&#xa0;» doivent avoir la même durée.</translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation>Une seule durée peut être utilisée dans un comportement. Donnez la même durée à chaque «&#xa0;depuis plus de&#xa0;».</translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation>Une seule chose peut être «&#xa0;dès que cela arrive&#xa0;». Les autres peuvent être «&#xa0;tant que c’est ainsi&#xa0;».</translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation>«&#xa0;Dès que cela arrive&#xa0;» et «&#xa0;depuis plus de&#xa0;» ne peuvent pas être utilisés ensemble.</translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation>Ce comportement a été écrit dans la vue technique&#xa0;; il peut être modifié là-bas.</translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation>tous les jours à %1</translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation>les %1 à %2</translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation>, et de nouveau après %1 si vous n’avez pas répondu</translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation>dès que %1</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 depuis plus de %2</translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation>, et de nouveau toutes les %1 tant que cela dure</translation>
    </message>
    <message>
        <source>It is so already: “%1” waits until it changes and becomes so again. If you mean “while it is so”, choose that.</source>
        <translation>C&apos;est déjà le cas : « %1 » attend que cela change puis le redevienne. Si vous voulez dire « tant que c&apos;est ainsi », choisissez cela.</translation>
    </message>
    <message>
        <source>“%1” is always so: it does not change when I do it.</source>
        <translation>« %1 » est toujours vrai : cela ne change rien au moment où je le fais.</translation>
    </message>
    <message>
        <source>You taught me “%1” twice; once is enough.</source>
        <translation>Vous m&apos;avez appris « %1 » deux fois ; une fois suffit.</translation>
    </message>
    <message>
        <source>“%1” and “%2” are both moments: they will almost never happen at the same time, so I would hardly ever do it. Make one of them “while it is so” or “at some time within the last”.</source>
        <translation>« %1 » et « %2 » sont deux moments : ils n&apos;arriveront presque jamais en même temps, je ne le ferais donc presque jamais. Mettez l&apos;un des deux sur « tant que c&apos;est ainsi » ou « à un moment dans les derniers ».</translation>
    </message>
    <message>
        <source>“%1” lasts only a moment: together with other conditions I would hardly ever find them all so. Choose “the moment it happens” or “at some time within the last”.</source>
        <translation>« %1 » ne dure qu&apos;un instant : avec d&apos;autres conditions, je ne les trouverais presque jamais toutes vraies. Choisissez « au moment où cela arrive » ou « à un moment dans les derniers ».</translation>
    </message>
    <message>
        <source>“%1” is either so or not, so this is always true: I would do it all the time.</source>
        <translation>« %1 » est soit ainsi, soit non : c&apos;est donc toujours vrai, je le ferais tout le temps.</translation>
    </message>
    <message>
        <source>“%1” cannot be two things at once, so I would never do it.</source>
        <translation>« %1 » ne peut pas être deux choses à la fois, je ne le ferais donc jamais.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation>l’ajout d’une étape</translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation>la suppression d’une étape</translation>
    </message>
    <message>
        <source>move a step</source>
        <translation>le déplacement d’une étape</translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation>l’ajout d’une condition</translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation>la suppression d’une condition</translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation>«&#xa0;uniquement sur demande&#xa0;»</translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation>l’arrêt de «&#xa0;uniquement sur demande&#xa0;»</translation>
    </message>
    <message>
        <source>name it</source>
        <translation>le changement de nom</translation>
    </message>
    <message>
        <source>change a step</source>
        <translation>modifier une étape</translation>
    </message>
    <message>
        <source>change a condition</source>
        <translation>modifier une condition</translation>
    </message>
</context>
<context>
    <name>ts::gui::FetchDetails</name>
    <message>
        <source>Choose one of the things in the house</source>
        <translation>Choisissez l’un des objets de la maison</translation>
    </message>
    <message>
        <source>Choose where in the house it should go</source>
        <translation>Choisissez où il doit aller dans la maison</translation>
    </message>
    <message>
        <source>What should I &amp;take?</source>
        <translation>Que dois-je &amp;emporter ?</translation>
    </message>
    <message>
        <source>&amp;Where should I take it?</source>
        <translation>&amp;Où dois-je l’emporter ?</translation>
    </message>
    <message>
        <source>I put it down there, or hand it over there when my arm cannot.</source>
        <translation>Je le pose là-bas, ou je le remets là-bas quand mon bras ne peut pas.</translation>
    </message>
    <message>
        <source>To which &amp;table?</source>
        <translation>À quelle &amp;table ?</translation>
    </message>
    <message>
        <source>I carry it on my tray; what my arm cannot pick up, you put on my tray.</source>
        <translation>Je le porte sur mon plateau ; ce que mon bras ne peut pas saisir, vous le posez sur mon plateau.</translation>
    </message>
    <message>
        <source>What should I &amp;bring you?</source>
        <translation>Que dois-je vous &amp;apporter ?</translation>
    </message>
    <message>
        <source>I look for it where it is at the time, and bring it to wherever you are.</source>
        <translation>Je le cherche là où il se trouve à ce moment-là et je vous l’apporte où que vous soyez.</translation>
    </message>
    <message>
        <source>What should I carr&amp;y?</source>
        <translation>Que dois-je &amp;porter ?</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation>J’ai commencé «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation>J’ai arrêté «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation>J’ai interrompu «&#xa0;%1&#xa0;» pour quelque chose de plus important</translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation>J’ai fini «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation>Je n’ai pas pu finir «&#xa0;%1&#xa0;»&#xa0;: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Quand</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Ce que j’ai fait</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Pourquoi</translation>
    </message>
    <message>
        <source> and </source>
        <translation> et </translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>parce que %1</translation>
    </message>
    <message>
        <source>all its steps are done</source>
        <translation>toutes ses étapes sont faites</translation>
    </message>
    <message>
        <source>it had done what it was for</source>
        <translation>il avait fait ce pour quoi il était là</translation>
    </message>
    <message>
        <source>At %1 on %2: %3.</source>
        <translation>À %1 le %2&#xa0;: %3.</translation>
    </message>
    <message>
        <source>This is “%1”, which you taught me: %2</source>
        <translation>C’est «&#xa0;%1&#xa0;», que vous m’avez appris&#xa0;: %2</translation>
    </message>
    <message>
        <source>It went wrong: %1. Then %2.</source>
        <translation>Cela a échoué&#xa0;: %1. Ensuite %2.</translation>
    </message>
    <message>
        <source>It stopped because %1.</source>
        <translation>Il s’est arrêté parce que %1.</translation>
    </message>
    <message>
        <source>I did it because %1.</source>
        <translation>Je l’ai fait parce que %1.</translation>
    </message>
    <message>
        <source>This step is %1.</source>
        <translation>Cette étape est %1.</translation>
    </message>
    <message>
        <source>you had not answered the reminder yet</source>
        <translation>vous n&apos;aviez pas encore répondu au rappel</translation>
    </message>
    <message>
        <source>you answered “%1”</source>
        <translation>vous avez répondu « %1 »</translation>
    </message>
    <message>
        <source>Stopped repeating “%1”</source>
        <translation>« %1 » n&apos;est plus répété</translation>
    </message>
    <message>
        <source>Will repeat “%1” as taught</source>
        <translation>Je répéterai « %1 » comme appris</translation>
    </message>
    <message>
        <source>Started “%1” again</source>
        <translation>« %1 » recommencé</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryPanel</name>
    <message>
        <source>Da&amp;y:</source>
        <translation>Jou&amp;r&#xa0;:</translation>
    </message>
    <message>
        <source>◀ &amp;Before</source>
        <translation>◀ A&amp;vant</translation>
    </message>
    <message>
        <source>Show the day before</source>
        <translation>Afficher la veille</translation>
    </message>
    <message>
        <source>The day shown</source>
        <translation>Le jour affiché</translation>
    </message>
    <message>
        <source>&amp;After ▶</source>
        <translation>A&amp;près ▶</translation>
    </message>
    <message>
        <source>Show the day after</source>
        <translation>Afficher le lendemain</translation>
    </message>
    <message>
        <source>T&amp;oday</source>
        <translation>Aujourd’&amp;hui</translation>
    </message>
    <message>
        <source>Show today (in the house&apos;s time)</source>
        <translation>Afficher aujourd’hui (à l’heure de la maison)</translation>
    </message>
    <message>
        <source>Which behaviour to show</source>
        <translation>Quel comportement afficher</translation>
    </message>
    <message>
        <source>Show the robot&apos;s helper ste&amp;ps</source>
        <translation>Afficher les étapes d’aide du ro&amp;bot</translation>
    </message>
    <message>
        <source>Also list the small steps a taught behaviour uses to do things once per occasion</source>
        <translation>Afficher aussi les petites étapes qu’un comportement appris utilise pour agir une fois par occasion</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Ce que j’ai fait</translation>
    </message>
    <message>
        <source>The house at that moment</source>
        <translation>La maison à ce moment</translation>
    </message>
    <message>
        <source>Why, in full</source>
        <translation>Pourquoi, en détail</translation>
    </message>
    <message>
        <source>Choose a behaviour and a time: I say which of its conditions were not met then</source>
        <translation>Choisissez un comportement et une heure&#xa0;: je dis lesquelles de ses conditions n’étaient pas remplies alors</translation>
    </message>
    <message>
        <source>E&amp;xport to CSV…</source>
        <translation>E&amp;xporter en CSV…</translation>
    </message>
    <message>
        <source>Save the entries listed here as a file a spreadsheet can open</source>
        <translation>Enregistrer les entrées listées ici dans un fichier qu’un tableur peut ouvrir</translation>
    </message>
    <message>
        <source>All behaviours</source>
        <translation>Tous les comportements</translation>
    </message>
    <message>
        <source>I did nothing on this day that is listed here.</source>
        <translation>Ce jour-là, je n’ai rien fait qui figure ici.</translation>
    </message>
    <message>
        <source>Choose a line to see the house at that moment and why.</source>
        <translation>Choisissez une ligne pour voir la maison à ce moment et pourquoi.</translation>
    </message>
    <message>
        <source>No picture was taken for this moment.</source>
        <translation>Aucune image n’a été prise à ce moment.</translation>
    </message>
    <message>
        <source>date</source>
        <translation>date</translation>
    </message>
    <message>
        <source>time</source>
        <translation>heure</translation>
    </message>
    <message>
        <source>behaviour</source>
        <translation>comportement</translation>
    </message>
    <message>
        <source>event</source>
        <translation>événement</translation>
    </message>
    <message>
        <source>what</source>
        <translation>quoi</translation>
    </message>
    <message>
        <source>why</source>
        <translation>pourquoi</translation>
    </message>
    <message>
        <source>what-the-robot-did-%1.csv</source>
        <translation>ce-que-le-robot-a-fait-%1.csv</translation>
    </message>
    <message>
        <source>Export to CSV</source>
        <translation>Exporter en CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>Fichiers CSV (*.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Could not export</source>
        <translation>Exportation impossible</translation>
    </message>
    <message>
        <source>The list was not saved: %1</source>
        <translation>La liste n’a pas été enregistrée&#xa0;: %1</translation>
    </message>
    <message>
        <source>started</source>
        <translation>commencé</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>arrêté</translation>
    </message>
    <message>
        <source>broken off</source>
        <translation>interrompu</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>terminé</translation>
    </message>
    <message>
        <source>step</source>
        <translation>étape</translation>
    </message>
    <message>
        <source>went wrong</source>
        <translation>a échoué</translation>
    </message>
    <message>
        <source>Sho&amp;w only:</source>
        <translation>Afficher seulemen&amp;t&#xa0;:</translation>
    </message>
    <message>
        <source>Why d&amp;idn&apos;t it do it?…</source>
        <translation>Pour&amp;quoi ne l’a-t-il pas fait&#xa0;?…</translation>
    </message>
    <message>
        <source>Saved 1 line to %1.</source>
        <translation>1 ligne enregistrée dans %1.</translation>
    </message>
    <message>
        <source>Saved %1 lines to %2.</source>
        <translation>%1 lignes enregistrées dans %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HousePanel</name>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation>L’objet dans la pièce&#xa0;: une porte, une lampe, la télévision, un siège…</translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation>Da&amp;ns la pièce&#xa0;:</translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation>L’o&amp;bjet&#xa0;:</translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation>Éta&amp;t&#xa0;:</translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation>tant que c’est ainsi</translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation>dès que cela arrive (une fois à chaque fois)</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>depuis plus de</translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation>à un moment au cours des dernières</translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation>Pour les choses qui ne durent qu’un instant, comme la sonnette</translation>
    </message>
    <message>
        <source>never</source>
        <translation>jamais</translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation>Si c’est toujours ainsi, je le refais après ce temps. «&#xa0;jamais&#xa0;»&#xa0;: une seule fois.</translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation>    et de nouveau to&amp;utes les</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Toute la maison</translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation>Veuillez choisir l’objet dans la pièce.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation>La maison</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Cliquez sur l’endroit dans la maison.</translation>
    </message>
    <message>
        <source>Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation>Cliquez sur l&apos;image d&apos;une lampe, de la télé ou d&apos;une porte pour la changer. Cliquez sur le sol pour y aller, sur un siège pour vous asseoir. Faites-vous glisser pour bouger. La molette de la souris zoome.</translation>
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
        <translation>Il n’y a pas de traduction en «&#xa0;%1&#xa0;».</translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation>La traduction en «&#xa0;%1&#xa0;» manque dans ce programme.</translation>
    </message>
</context>
<context>
    <name>ts::gui::MainWindow</name>
    <message>
        <source>Teach Me – Show Me: %1</source>
        <translation>Teach Me – Show Me&#xa0;: %1</translation>
    </message>
    <message>
        <source>The robot has not said anything yet.</source>
        <translation>Le robot n’a encore rien dit.</translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation>Apprenez-moi du &amp;nouveau</translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation>Apprendre au robot quoi faire, et quand (Ctrl+N)</translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation>Me&amp;s leçons</translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation>Ce que j’ai fa&amp;it</translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation>La &amp;maison</translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation>Le robot a dit&#xa0;: «&#xa0;%1&#xa0;» (à %2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation>&amp;Enseigner</translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation>Apprenez-moi quelque chose de &amp;nouveau…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation>Texte plus &amp;grand</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>Texte plus &amp;petit</translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation>Parler à &amp;voix haute</translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation>Le robot dit ses paroles à voix haute, en plus de la bulle</translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation>Détails &amp;techniques (pour les installateurs)</translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation>Taille du texte %1 %</translation>
    </message>
    <message>
        <source>The house now</source>
        <translation>La maison maintenant</translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation>Détails techniques&#xa0;: tous les comportements que j’exécute</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Cliquez sur l’endroit dans la maison.</translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation>Je le ferai désormais.</translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation>Apprenez-moi quelque chose de nouveau</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation>Veuillez d’abord terminer ou annuler ce que vous m’apprenez, puis choisir la langue.</translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation>M&amp;ontrez-moi</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Réglages…</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Réglages enregistrés.</translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per occasion” so it acts once until its conditions have stopped holding.</source>
        <translation>Tous les comportements que j’exécute, tels que les modèles les ont créés. Double-cliquez sur une priorité pour la changer (la plus haute l’emporte)&#xa0;; décochez «&#xa0;Peut être interrompu&#xa0;» pour que rien ne puisse l’interrompre&#xa0;; cochez «&#xa0;Une fois par occasion&#xa0;» pour qu’il n’agisse qu’une fois tant que ses conditions restent remplies.</translation>
    </message>
    <message>
        <source>&amp;Messages to carers…</source>
        <translation>&amp;Messages aux aidants…</translation>
    </message>
    <message>
        <source>&amp;Export behaviours…</source>
        <translation>&amp;Exporter les comportements…</translation>
    </message>
    <message>
        <source>Save the behaviours in a file, to take them to another home</source>
        <translation>Enregistrer les comportements dans un fichier, pour les emporter dans une autre maison</translation>
    </message>
    <message>
        <source>&amp;Import behaviours…</source>
        <translation>&amp;Importer des comportements…</translation>
    </message>
    <message>
        <source>Add the behaviours of a file another home exported</source>
        <translation>Ajouter les comportements d’un fichier exporté par une autre maison</translation>
    </message>
    <message>
        <source>Export behaviours</source>
        <translation>Exporter les comportements</translation>
    </message>
    <message>
        <source>behaviours.json</source>
        <translation>comportements.json</translation>
    </message>
    <message>
        <source>Behaviours (*.json)</source>
        <translation>Comportements (*.json)</translation>
    </message>
    <message>
        <source>Import behaviours</source>
        <translation>Importer des comportements</translation>
    </message>
    <message>
        <source>Teach Me – Show Me: %1 (the real house)</source>
        <translation>Teach Me – Show Me : %1 (la vraie maison)</translation>
    </message>
    <message>
        <source>When the house started</source>
        <translation>Au démarrage de la maison</translation>
    </message>
    <message>
        <source>The house has started. Please note:</source>
        <translation>La maison a démarré. À noter :</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (teachshow simulate lists them all).</source>
        <translation>
            <numerusform>… et %n autre (teachshow simulate les liste toutes).</numerusform>
            <numerusform>… et %n autres (teachshow simulate les liste toutes).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::MessagesDialog</name>
    <message>
        <source>Messages to carers</source>
        <translation>Messages aux aidants</translation>
    </message>
    <message>
        <source>Messages to carers, newest first</source>
        <translation>Messages aux aidants, les plus récents d’abord</translation>
    </message>
    <message>
        <source>No messages yet. When a behaviour sends a message to a carer, it shows here.</source>
        <translation>Aucun message pour l’instant. Quand un comportement envoie un message à un aidant, il apparaît ici.</translation>
    </message>
    <message>
        <source>Messages to carers: %1, newest first.</source>
        <translation>Messages aux aidants&#xa0;: %1, les plus récents d’abord.</translation>
    </message>
</context>
<context>
    <name>ts::gui::OutboxModel</name>
    <message>
        <source>The messages could not be read: %1</source>
        <translation>Les messages n’ont pas pu être lus&#xa0;: %1</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Envoyé</translation>
    </message>
    <message>
        <source>Could not be sent</source>
        <translation>N’a pas pu être envoyé</translation>
    </message>
    <message>
        <source>Waiting: no way to send messages is set up</source>
        <translation>En attente&#xa0;: aucun moyen d’envoyer des messages n’est configuré</translation>
    </message>
    <message>
        <source>“%1” asked for it</source>
        <translation>«&#xa0;%1&#xa0;» l’a demandé</translation>
    </message>
    <message>
        <source>To %1: %2</source>
        <translation>À %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Quand</translation>
    </message>
    <message>
        <source>To</source>
        <translation>À</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Message</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Pourquoi</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlacePanel</name>
    <message>
        <source>you are</source>
        <translation>vous êtes</translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation>je (le robot) suis</translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation>Montrez-le-moi sur la maison</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Cliquez ici, puis cliquez sur l’endroit dans l’image de la maison</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>depuis plus de</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Q&amp;uand&#xa0;:</translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation>Da&amp;ns ou à&#xa0;:</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>dans la pièce %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>à l’endroit %1</translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation>Veuillez choisir l’endroit.</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlanPreview</name>
    <message>
        <source>go into the %1</source>
        <translation>aller dans la pièce %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>aller à %1</translation>
    </message>
    <message>
        <source>come to you</source>
        <translation>venir vers vous</translation>
    </message>
    <message>
        <source>pick up the %1</source>
        <translation>prendre %1</translation>
    </message>
    <message>
        <source>put the %1 down there</source>
        <translation>poser %1 là-bas</translation>
    </message>
    <message>
        <source>hand you the %1 on my tray</source>
        <translation>vous tendre %1 sur mon plateau</translation>
    </message>
    <message>
        <source>ask you to put the %1 on my tray</source>
        <translation>vous demander de poser %1 sur mon plateau</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 et %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>“%1”: as the house is now I could not, because %2. You can save it all the same: I plan again each time, and the house may have changed by then.</source>
        <translation>« %1 » : dans l’état actuel de la maison, je ne pourrais pas, car %2. Vous pouvez l’enregistrer quand même : je planifie à nouveau chaque fois, et la maison aura peut-être changé d’ici là.</translation>
    </message>
    <message>
        <source>“%1”: as the house is now there is nothing to do.</source>
        <translation>« %1 » : dans l’état actuel de la maison, il n’y a rien à faire.</translation>
    </message>
    <message>
        <source>%1 …</source>
        <translation>%1 …</translation>
    </message>
    <message>
        <source>“%1”: as the house is now I will %2.</source>
        <translation>« %1 » : dans l’état actuel de la maison, je vais %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::QuestionBar</name>
    <message>
        <source>The robot asks: %1</source>
        <translation>Le robot demande : %1</translation>
    </message>
    <message>
        <source>Answer the robot: “%1” (Alt+%2)</source>
        <translation>Répondre au robot : « %1 » (Alt+%2)</translation>
    </message>
    <message>
        <source>The robot&apos;s screen offers:</source>
        <translation>L’écran du robot propose :</translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation>Ce que je ne fais PAS</translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation>%1&#xa0;: %2 %3, enregistrement en cours</translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation>%1&#xa0;: %2 %3, %4</translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation>Ce que vous avez fait qui n’est aucune des activités&#xa0;: j’apprends à les distinguer.</translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation>Un enregistrement de «&#xa0;%1&#xa0;». Sélectionnez-le pour le renommer ou le supprimer.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation>Est-ce bien cela&#xa0;?</translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation>Voici ce que vous m’avez appris. Appuyez sur «&#xa0;Retour&#xa0;» pour changer quelque chose, ou sur «&#xa0;Faites-moi faire cela désormais&#xa0;» quand cela vous convient.</translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation>Le nom que j’affiche dans la liste des choses qu’on m’a apprises</translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation>Le &amp;nommer&#xa0;:</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Afficher les détails &amp;techniques</translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation>Pour les installateurs&#xa0;: les comportements, les repères de mémoire et les requêtes de base de données que j’utiliserai</translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation>Ce que vous m’avez appris&#xa0;:</translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation>Quand vous me le demandez&#xa0;: %1.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, puis </translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation>Un savoir-faire (un comportement lancé par d’autres comportements), sans préconditions.</translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation>Modèle&#xa0;: %1, priorité %2, %3</translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation>peut être interrompu</translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation>ne peut pas être interrompu</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Déclencheur</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Précondition</translation>
    </message>
    <message>
        <source>Also</source>
        <translation>Aussi</translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation>Enregistré maintenant sous forme de ces comportements&#xa0;:</translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation>• %1 (priorité %2, %3)</translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation>Repères de mémoire (capteurs sémantiques)&#xa0;: %1</translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation>Les modèles créent aussi les comportements de remise à zéro et les repères de mémoire lors de l’enregistrement&#xa0;; la vue technique de la fenêtre principale les liste.</translation>
    </message>
    <message>
        <source>Please give it a name, so you can find it in the list (for example “%1”).</source>
        <translation>Donnez-lui un nom, pour le retrouver dans la liste (par exemple « %1 »).</translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation>La voix du robot ne peut pas être entendue sur cet ordinateur&#xa0;; ses paroles s’affichent donc dans une bulle dans la maison.</translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation>Ce que j’ai appris</translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation>Voici les règles que j’utilise pour reconnaître chaque activité. Le chiffre entre parenthèses indique combien de fois la règle était juste dans ce que vous m’avez montré.</translation>
    </message>
    <message>
        <source>The rules</source>
        <translation>Les règles</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Afficher les détails &amp;techniques</translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation>Chaque ensemble de règles du modèle C4.5 amplifié (boosting), et ce à partir de quoi il a appris</translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation>    Appris à partir de %1 instants de l’activité et de %2 autres instants&#xa0;; règles C4.5 amplifiées, %3 essais&#xa0;:</translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation>    Essai %1</translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation>Je n’ai encore rien appris. Montrez-moi une activité, puis appuyez sur «&#xa0;Apprendre&#xa0;».</translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation>Quelqu’un à la porte</translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation>nulle part</translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation>%1&#xa0;: %2 depuis %3</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Pièce</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Maintenant</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Depuis</translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>Test of “%1”</source>
        <translation>Essai de «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation>vous m’avez demandé de l’essayer</translation>
    </message>
    <message>
        <source>The real house gave no sensors.</source>
        <translation>La vraie maison n’a fourni aucun capteur.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot go faster.</source>
        <translation>C’est la vraie maison : son heure est l’heure réelle, elle ne peut pas aller plus vite.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot be paused.</source>
        <translation>C’est la vraie maison : son heure est l’heure réelle, elle ne peut pas être mise en pause.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, I cannot jump ahead.</source>
        <translation>C’est la vraie maison : son heure est l’heure réelle, je ne peux pas avancer.</translation>
    </message>
    <message>
        <source>I do not know anything called “%1” any more.</source>
        <translation>Je ne connais plus rien qui s&apos;appelle « %1 ».</translation>
    </message>
    <message>
        <source>“%1”, as you asked</source>
        <translation>« %1 », comme vous l&apos;avez demandé</translation>
    </message>
    <message>
        <source>you asked me to do it now</source>
        <translation>vous m&apos;avez demandé de le faire maintenant</translation>
    </message>
    <message>
        <source>Something could not be saved: %1</source>
        <translation>Quelque chose n&apos;a pas pu être enregistré : %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::SettingsDialog</name>
    <message>
        <source>forever</source>
        <translation>pour toujours</translation>
    </message>
    <message>
        <source>1 year</source>
        <translation>1 an</translation>
    </message>
    <message numerus="yes">
        <source>%n days</source>
        <translation>
            <numerusform>%n jour</numerusform>
            <numerusform>%n jours</numerusform>
        </translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Réglages</translation>
    </message>
    <message>
        <source>Older changes of the sensors are thinned out to save room</source>
        <translation>Les changements plus anciens des capteurs sont allégés pour gagner de la place</translation>
    </message>
    <message>
        <source>&amp;Keep the detailed sensor log for:</source>
        <translation>&amp;Garder le journal détaillé des capteurs pendant&#xa0;:</translation>
    </message>
    <message>
        <source>What you taught me, what you showed me and what I learnt are always kept.</source>
        <translation>Ce que vous m’avez appris, ce que vous m’avez montré et ce que j’ai appris sont toujours gardés.</translation>
    </message>
    <message>
        <source>The choice could not be saved: %1</source>
        <translation>Le choix n’a pas pu être enregistré&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation>Je suis déjà en train d’apprendre.</translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation>Veuillez d’abord appuyer sur «&#xa0;J’ai terminé&#xa0;»&#xa0;; ensuite je pourrai apprendre ce que vous m’avez montré.</translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation>Il n’y a encore rien à apprendre&#xa0;: veuillez d’abord me montrer une activité.</translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation>L’apprentissage a été arrêté. Ce que je savais avant est conservé.</translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation>J’ai appris&#xa0;: %1. Appuyez sur «&#xa0;Testez-moi&#xa0;» et refaites-le pour voir si je le reconnais.</translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation>Cette activité est en cours d’enregistrement&#xa0;; veuillez d’abord terminer.</translation>
    </message>
    <message>
        <source>I stopped before checking how well I recognise it.</source>
        <translation>Je me suis arrêté avant de vérifier si je le reconnais bien.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation>1 instant</translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation>%1 instants</translation>
    </message>
    <message>
        <source>Show me</source>
        <translation>Montrez-moi</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Renommer</translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation>Comment cette activité doit-elle s’appeler&#xa0;?</translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation>J’apprends «&#xa0;%1&#xa0;»… %p %</translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation>Montrez-moi ce que vous faites</translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation>Écrivez ce que vous faites, appuyez sur le bouton vert et faites-le dans la maison (allumez et éteignez des choses, déplacez la personne). Appuyez sur le bouton rouge quand vous avez terminé.</translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation>&amp;Que faites-vous&#xa0;?</translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation>par exemple&#xa0;: Préparer à manger</translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation>Quelques mots pour ce que vous faites, comme «&#xa0;Préparer à manger&#xa0;» ou «&#xa0;Regarder la télévision&#xa0;»</translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation>&amp;Commencer à me montrer</translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation>J’ai &amp;terminé</translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation>Appuyez ici quand vous avez fini ce que vous me montrez</translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation>Ce que vous me montrez</translation>
    </message>
    <message>
        <source>For</source>
        <translation>Durée</translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation>Ce que vous me montrez maintenant</translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation>Enre&amp;gistrer ce que je ne fais PAS</translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation>Faites d’autres choses dans la maison (aucune de vos activités), pour que j’apprenne à les distinguer</translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation>Ce que vous m’avez montré</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Enregistrements</translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation>Montrez-m’en &amp;plus</translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation>Enregistrer encore une fois l’activité choisie, pour que je l’apprenne mieux</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>C&amp;hanger le nom…</translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation>Donner un autre nom à l’activité choisie</translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation>Supp&amp;rimer…</translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation>Supprimer l’enregistrement choisi</translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation>Appren&amp;dre</translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation>Apprendre toutes les activités que vous m’avez montrées</translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation>&amp;Voir les règles</translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation>Voir, en mots, comment je reconnais chaque activité</translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation>Teste&amp;z-moi</translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation>Refaites une activité et voyez si je la reconnais</translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation>Arrê&amp;ter d’apprendre</translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation>Veuillez d’abord écrire ce que vous faites dans «&#xa0;%1&#xa0;», par exemple «&#xa0;Faire une boisson chaude&#xa0;».</translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation>Veuillez d’abord écrire ce que vous faites, par exemple «&#xa0;Préparer à manger&#xa0;».</translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Ce nom est trop long (%1 lettres). Veuillez utiliser quelques mots, au plus %2 lettres.</translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation>Vous me montrez déjà trois activités l’une dans l’autre, et je ne peux pas aller plus loin. Appuyez d’abord sur «&#xa0;J’ai terminé&#xa0;».</translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation>Vous m’avez déjà montré «&#xa0;%1&#xa0;». Pour m’en montrer plus, choisissez un de ses enregistrements ci-dessous et appuyez sur «&#xa0;Montrez-m’en plus&#xa0;»&#xa0;; ou écrivez un autre nom.</translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation>Vous enregistrez ce que vous ne faites PAS&#xa0;; appuyez d’abord sur «&#xa0;J’ai terminé&#xa0;».</translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation>Faites-le maintenant dans la maison. Appuyez sur le bouton rouge quand c’est fini.</translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation>ce que vous ne faites pas</translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation>«&#xa0;%1&#xa0;» est terminé. Continuez, ou appuyez de nouveau sur le bouton rouge.</translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation>Merci&#xa0;: j’ai enregistré %1 de «&#xa0;%2&#xa0;».</translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation>Maintenant, faites d’autres choses dans la maison, aucune de vos activités. Appuyez sur le bouton rouge quand vous avez terminé.</translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation>Veuillez écrire un nom, par exemple «&#xa0;Préparer à manger&#xa0;».</translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation>«&#xa0;%1&#xa0;» s’appelle maintenant «&#xa0;%2&#xa0;».</translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation>ce que vous ne faites PAS</translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation>Supprimer cet enregistrement de «&#xa0;%1&#xa0;»&#xa0;? Cela ne peut pas être annulé.</translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation>L’enregistrement est supprimé. Appuyez sur «&#xa0;Apprendre&#xa0;» pour apprendre de nouveau à partir de ce qui reste.</translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation>Vous faites quelque chose qui en fait partie&#xa0;? Écrivez &amp;quoi&#xa0;:</translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation>&amp;Commencer ceci à l’intérieur</translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation>Commencer une activité plus petite à l’intérieur de «&#xa0;%1&#xa0;» (jusqu’à trois niveaux)</translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation>Commencer à enregistrer ce que vous faites dans la maison</translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation>par exemple&#xa0;: Faire une boisson chaude</translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation>Appuyez ici quand «&#xa0;%1&#xa0;» est fini</translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation>ce que je ne fais PAS</translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation>Je regarde ce que vous faites qui n’est PAS une de vos activités.</translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation>Je regarde&#xa0;: «&#xa0;%1&#xa0;».</translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation>Je regarde&#xa0;: «&#xa0;%1&#xa0;», à l’intérieur de «&#xa0;%2&#xa0;».</translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation>Ce que je ne fais PAS</translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation>Enregistré jusqu’ici&#xa0;: %1.</translation>
    </message>
    <message>
        <source>Checking what I learnt on what you showed me… %p %</source>
        <translation>Je vérifie ce que j’ai appris sur ce que vous m’avez montré… %p %</translation>
    </message>
    <message>
        <source>How well I recognise what you showed me (I checked each demonstration with what I learnt from the others):</source>
        <translation>Si je reconnais bien ce que vous m’avez montré (j’ai vérifié chaque démonstration avec ce que j’ai appris des autres)&#xa0;:</translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation>Aller à un endroit</translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation>Venir là où vous êtes</translation>
    </message>
    <message>
        <source>Say something</source>
        <translation>Dire quelque chose</translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation>Lever ou baisser mon plateau</translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation>Attendre un moment</translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation>Ce que j’ai appris&#xa0;: «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation>Je me rends à un endroit de la maison que vous choisissez.</translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation>Je viens là où vous êtes à ce moment-là.</translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation>Je dis les mots que vous écrivez, à voix haute et dans une bulle.</translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation>Je lève mon plateau (pour porter quelque chose) ou je le baisse.</translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation>J’attends un moment avant l’étape suivante.</translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation>Quelque chose que j’ai appris avant, utilisé comme une étape de ceci.</translation>
    </message>
    <message>
        <source>Bring me something</source>
        <translation>M’apporter quelque chose</translation>
    </message>
    <message>
        <source>Take something to a place</source>
        <translation>Emporter quelque chose à un endroit</translation>
    </message>
    <message>
        <source>Carry something to the table</source>
        <translation>Porter quelque chose à la table</translation>
    </message>
    <message>
        <source>I fetch a thing you choose and hand it to you, wherever it is then.</source>
        <translation>J’apporte un objet que vous choisissez et je vous le remets, où qu’il soit à ce moment-là.</translation>
    </message>
    <message>
        <source>I take a thing you choose to a place you choose and put it down there.</source>
        <translation>J’emporte un objet que vous choisissez à un endroit que vous choisissez et je l’y pose.</translation>
    </message>
    <message>
        <source>I carry a thing you choose, such as the meal, to a table on my tray.</source>
        <translation>Je porte un objet que vous choisissez, comme le repas, jusqu’à une table sur mon plateau.</translation>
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
        <translation>Apprenez-moi quelque chose de nouveau</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Suivant</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Retour</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation>&amp;Faites-moi faire cela désormais</translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation>Passer à la question suivante</translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation>Revenir en arrière et changer ce que vous avez dit</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation>Modifier «&#xa0;%1&#xa0;»</translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation>%1 (savoir-faire)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(aucune)</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Comportement</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Priorité</translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation>Peut être interrompu</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Activé</translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation>Préconditions (SQL)</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Étapes</translation>
    </message>
    <message>
        <source>Ticked: after it has run, it waits until its conditions have stopped holding before it runs again. The same message to a carer is sent at most once in 10 minutes in any case.</source>
        <translation>Coché : après s’être exécuté, il attend que ses conditions ne soient plus remplies avant de s’exécuter à nouveau. Dans tous les cas, un même message à un aidant est envoyé au plus une fois toutes les 10 minutes.</translation>
    </message>
    <message>
        <source>Once per occasion</source>
        <translation>Une fois par occasion</translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation>Testez-moi</translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation>Refaites l’activité dans la maison. Une barre devient verte quand je pense que vous la faites (sûr à plus de 50 %).</translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation>Je n’ai encore appris aucune activité. Montrez-m’en d’abord une, puis appuyez sur «&#xa0;Apprendre&#xa0;».</translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation>À quel point j’étais sûr ces %1 dernières minutes&#xa0;:</translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation>&amp;Continuer à me montrer</translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation>Arrêter le test et revenir à l’enregistrement et à l’apprentissage</translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation>%1 (fait partie de «&#xa0;%2&#xa0;»)</translation>
    </message>
    <message>
        <source>Why?</source>
        <translation>Pourquoi&#xa0;?</translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation>Afficher les règles derrière ma réponse pour «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation>Je suis sûr à %1 % que vous faites «&#xa0;%2&#xa0;», parce que&#xa0;:</translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation>aucune règle ne correspond à ce qui se passe maintenant.</translation>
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
        <translation>Appuyez sur Espace pour le changer</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsPanel</name>
    <message>
        <source>&amp;Things in this room:</source>
        <translation>&amp;Objets dans cette pièce :</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Pièce</translation>
    </message>
    <message>
        <source>Things in this room</source>
        <translation>Objets dans cette pièce</translation>
    </message>
    <message>
        <source>Tick a thing to switch it on or open it; Space switches the one selected.</source>
        <translation>Cochez un objet pour l&apos;allumer ou l&apos;ouvrir ; Espace change celui qui est choisi.</translation>
    </message>
    <message>
        <source>Show &amp;names on the house</source>
        <translation>Afficher les &amp;noms</translation>
    </message>
    <message>
        <source>Write every thing&apos;s name under its picture</source>
        <translation>Écrire le nom de chaque objet sous son image</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Toute la maison</translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation>L’heure dans la maison</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>Mettre en pa&amp;use</translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation>Arrêter l’horloge de la maison (appuyez de nouveau pour continuer)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Temps réel</translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation>Le temps dans la maison passe %1 fois plus vite</translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation>ex. 11:59</translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation>Écrivez une heure et appuyez sur «&#xa0;Avancer jusqu’à&#xa0;» pour avancer l’horloge jusqu’à cette heure</translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation>Avancer &amp;jusqu’à</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation>  (en pause)</translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation>«&#xa0;%1&#xa0;» n’est pas une heure. Écrivez-la comme 11:59 ou 17:00.</translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation>L’horloge a avancé jusqu’à %1.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time</source>
        <translation>C’est la vraie maison : son heure est l’heure réelle</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation>Que dois-je faire&#xa0;?</translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation>Voici les choses que je sais déjà faire. Choisissez-en une, remplissez les détails et appuyez sur «&#xa0;Apprendre&#xa0;». Vous pouvez m’apprendre plusieurs étapes, l’une après l’autre.</translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation>Ce que je sais faire</translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation>Où dois-je aller&#xa0;?</translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation>Choisissez un endroit de la maison dans la liste</translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation>Montrez-le-moi sur la &amp;maison</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Cliquez ici, puis cliquez sur l’endroit dans l’image de la maison</translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation>Je viendrai là où vous êtes à ce moment-là.</translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation>&amp;Que dois-je dire&#xa0;?</translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation>Par exemple&#xa0;: C’est l’heure de votre médicament</translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation>Écrivez les mots que je dois dire, puis appuyez sur Entrée ou sur «&#xa0;Apprendre&#xa0;»</translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation>Lever mon plateau (pour porter quelque chose)</translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation>Baisser mon plateau</translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation>Attendre</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Apprendre</translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation>Mettre cette étape dans ma mémoire</translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation>Vos étapes, dans l’ordre</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Vers le &amp;haut</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Vers le &amp;bas</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Enlever</translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation>Oublier l’étape sélectionnée</translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation>Je &amp;peux&#xa0;:</translation>
    </message>
    <message>
        <source>Details:</source>
        <translation>Détails&#xa0;:</translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation>Vos étapes, dans l’&amp;ordre où je les ferai&#xa0;:</translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation>Je ferai tout ce que vous m’avez appris sous le nom «&#xa0;%1&#xa0;».</translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation>Je ne peux pas aller là. Veuillez choisir un des endroits de la liste.</translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation>Je ne peux pas atteindre %1 depuis là où je suis&#xa0;: le chemin est bloqué. Veuillez choisir un autre endroit.</translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation>Choisissez d’abord une des choses que je sais faire, à gauche.</translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation>Veuillez choisir où je dois aller.</translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation>Veuillez écrire les mots que je dois dire.</translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation>Ce n’est pas un endroit où je peux aller. Veuillez cliquer plus près d’un endroit (une chaise, le canapé, une porte) ou en choisir un dans la liste.</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation>Apprenez-moi au moins une chose à faire&#xa0;: choisissez-la, remplissez les détails, puis appuyez sur «&#xa0;Apprendre&#xa0;».</translation>
    </message>
    <message>
        <source>Those words are too long for me to say (%1 letters). Please use at most %2 letters.</source>
        <translation>Ces mots sont trop longs pour que je les dise (%1 lettres). Veuillez utiliser au plus %2 lettres.</translation>
    </message>
    <message>
        <source>The words have a character I cannot say (such as a control character). Please type them again.</source>
        <translation>Les mots contiennent un caractère que je ne peux pas dire (comme un caractère de contrôle). Veuillez les retaper.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>&amp;Modifier</translation>
    </message>
    <message>
        <source>Put the details above in the place of the step that is selected</source>
        <translation>Mettre les détails ci-dessus à la place de l&apos;étape choisie</translation>
    </message>
    <message>
        <source>First choose the step to change in the list below.</source>
        <translation>Choisissez d&apos;abord dans la liste ci-dessous l&apos;étape à modifier.</translation>
    </message>
    <message>
        <source>Please choose which thing I should fetch or carry.</source>
        <translation>Veuillez choisir l’objet que je dois aller chercher ou porter.</translation>
    </message>
    <message>
        <source>Please choose where I should take it.</source>
        <translation>Veuillez choisir où je dois l’emporter.</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation>secondes</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>minutes</translation>
    </message>
    <message>
        <source>hours</source>
        <translation>heures</translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation>Quand dois-je le faire&#xa0;?</translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation>Choisissez ce qui doit me le faire faire, remplissez les détails et appuyez sur «&#xa0;Apprendre&#xa0;». Si vous m’apprenez plusieurs choses, j’attends qu’elles soient toutes vraies.</translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation>Quand quelque chose se &amp;passe dans la maison</translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation>Une porte s’ouvre, la télévision est allumée, on sonne à la porte…</translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation>Quand vous faites quelque &amp;chose</translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation>Quelque chose que vous m’avez montré dans «&#xa0;Montrez-moi&#xa0;», comme préparer à manger</translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation>Quand vous ou moi sommes à un &amp;endroit</translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation>Là où vous êtes, ou là où je suis</translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation>À une heure ou un &amp;jour</translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation>Comme un agenda&#xa0;: une heure, certains jours, ou un moment de la journée</translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation>Uniquement sur &amp;demande</translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation>Je l’apprends comme un nouveau savoir-faire et je le fais quand vous me le demandez, ou comme partie d’autre chose que vous m’apprenez</translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation>Je ne le ferai pas de moi-même. Je le garderai dans la liste des choses que je sais faire, pour que vous puissiez l’utiliser dans d’autres choses que vous m’apprenez, et vous pouvez me demander de le faire avec «&#xa0;Tester maintenant&#xa0;» dans la fenêtre principale.</translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation>Cochez ceci quand cette condition ou celle du dessus doit suffire</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Apprendre</translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation>Mettre cette condition dans ma mémoire</translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation>Quand je le ferai</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>En&amp;lever</translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation>Oublier la condition sélectionnée</translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation>Je le ferai &amp;quand&#xa0;:</translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation>Combien de temps&#xa0;? Veuillez donner une durée plus longue que zéro.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation>Un rappel à une heure précise ne peut pas encore être combiné avec d’autres conditions. Retirez d’abord les autres, ou apprenez-le-moi à part.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation>Un rappel à une heure précise ne peut pas encore être combiné avec d’autres conditions.</translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation>Ce n’est pas un des endroits que je connais. Veuillez cliquer plus près d’un endroit ou en choisir un dans la liste.</translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation>Dites-moi quand je dois le faire&#xa0;: choisissez, remplissez les détails et appuyez sur «&#xa0;Apprendre&#xa0;». Ou choisissez «&#xa0;Uniquement sur demande&#xa0;».</translation>
    </message>
    <message>
        <source>First choose the condition to change in the list below.</source>
        <translation>Choisissez d&apos;abord dans la liste ci-dessous la condition à modifier.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>&amp;Modifier</translation>
    </message>
    <message>
        <source>Put the details above in the place of the condition that is selected</source>
        <translation>Mettre les détails ci-dessus à la place de la condition choisie</translation>
    </message>
    <message>
        <source>O&amp;r: another way it can be</source>
        <translation>&amp;Ou&#xa0;: une autre possibilité</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhyDialog</name>
    <message>
        <source>Why didn&apos;t it do it?</source>
        <translation>Pourquoi ne l’a-t-il pas fait&#xa0;?</translation>
    </message>
    <message>
        <source>&amp;Behaviour:</source>
        <translation>&amp;Comportement&#xa0;:</translation>
    </message>
    <message>
        <source>&amp;At:</source>
        <translation>À l’&amp;heure&#xa0;:</translation>
    </message>
    <message>
        <source>What it waits for, as it was then:</source>
        <translation>Ce qu’il attend, tel que c’était alors&#xa0;:</translation>
    </message>
    <message>
        <source>Its conditions, met or not</source>
        <translation>Ses conditions, remplies ou non</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Fermer</translation>
    </message>
    <message>
        <source>I have not been taught anything yet, so there is nothing to explain.</source>
        <translation>On ne m’a encore rien appris, il n’y a donc rien à expliquer.</translation>
    </message>
    <message>
        <source>✓ yes: %1</source>
        <translation>✓ oui&#xa0;: %1</translation>
    </message>
    <message>
        <source>✗ no: %1</source>
        <translation>✗ non&#xa0;: %1</translation>
    </message>
    <message>
        <source>met: %1</source>
        <translation>remplie&#xa0;: %1</translation>
    </message>
    <message>
        <source>not met: %1</source>
        <translation>non remplie&#xa0;: %1</translation>
    </message>
    <message>
        <source>It waits for nothing: it may run at any time.</source>
        <translation>Il n’attend rien&#xa0;: il peut s’exécuter à tout moment.</translation>
    </message>
</context>
<context>
    <name>ts::gui::style</name>
    <message>
        <source> minute</source>
        <translation> minute</translation>
    </message>
    <message>
        <source> minutes</source>
        <translation> minutes</translation>
    </message>
</context>
</TS>
