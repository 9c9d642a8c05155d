CREATE TABLE `Sequences` (`name` text, `priority` int);
CREATE TABLE `ActionRules` (`name` text);
