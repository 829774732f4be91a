<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>AtomicFile</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 に書き込めません: %2</translation>
    </message>
    <message>
        <source>Cannot replace %1: %2</source>
        <translation>%1 を置き換えられません: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 を開けません: %2</translation>
    </message>
    <message>
        <source>Cannot read %1</source>
        <translation>%1 を読み込めません</translation>
    </message>
</context>
<context>
    <name>Checkpoint</name>
    <message>
        <source>Cannot serialise the checkpoint %1: %2</source>
        <translation>チェックポイント %1 を書き出せません: %2</translation>
    </message>
    <message>
        <source>The model file %1 does not exist</source>
        <translation>モデルファイル %1 がありません</translation>
    </message>
    <message>
        <source>%1 is not a complete model file (truncated or damaged)</source>
        <translation>%1 は完全なモデルファイルではありません（途中で切れているか、壊れています）</translation>
    </message>
    <message>
        <source>%1 is not an inbetween-studio model file</source>
        <translation>%1 は中割りスタジオのモデルファイルではありません</translation>
    </message>
    <message>
        <source>%1 has model format version %2; this program reads version %3</source>
        <translation>%1 のモデル形式はバージョン %2 です。このプログラムが読めるのはバージョン %3 です</translation>
    </message>
    <message>
        <source>%1 has unreadable training settings: %2</source>
        <translation>%1 の学習設定を読み取れません: %2</translation>
    </message>
    <message>
        <source>%1 is missing parts of a model file</source>
        <translation>%1 にはモデルファイルの一部が欠けています</translation>
    </message>
    <message>
        <source>%1: the stored weights do not match the network its settings describe</source>
        <translation>%1: 保存された重みが、設定に書かれたネットワークと合いません</translation>
    </message>
    <message>
        <source>%1 holds no optimizer state; it cannot be resumed</source>
        <translation>%1 にはオプティマイザーの状態がないため、続きから学習できません</translation>
    </message>
    <message>
        <source>%1: the optimizer state is damaged</source>
        <translation>%1: オプティマイザーの状態が壊れています</translation>
    </message>
    <message>
        <source>The network&apos;s correction is not used: the cut is too short to check it on drawings held out of training. Inbetweens come from the drawings moved along the motion.</source>
        <translation>ネットワークの補正は使いません。カットが短く、学習から外した絵で補正を確かめられないためです。中割りは、動きに沿って移動した絵から作ります。</translation>
    </message>
    <message numerus="yes">
        <source>%1 against %2 for the drawings moved along the motion, on %n inbetween(s) of the cut that it did not learn from</source>
        <translation>
            <numerusform>学習に使っていないこのカットの中割り %n 枚でのスコアは %1（動きに沿って移動しただけの絵は %2）</numerusform>
        </translation>
    </message>
    <message>
        <source>The network&apos;s correction is used: it scored %1 (lower is better).</source>
        <translation>ネットワークの補正を使います。%1 でした（低いほど良い）。</translation>
    </message>
    <message>
        <source>The network&apos;s correction is not used: it scored %1 (lower is better). Inbetweens come from the drawings moved along the motion.</source>
        <translation>ネットワークの補正は使いません。%1 でした（低いほど良い）。中割りは、動きに沿って移動した絵から作ります。</translation>
    </message>
    <message>
        <source>The network&apos;s correction is not used: the motion holds this cut&apos;s drawings, and erasing from a held drawing would only break its lines.</source>
        <translation>ネットワークの補正は使いません。このカットの動きは止め（絵を動かさない）で、止めた絵から消すと線が途切れるだけだからです。</translation>
    </message>
</context>
<context>
    <name>Cli</name>
    <message>
        <source>inbetween: %1</source>
        <translation>inbetween: %1</translation>
    </message>
    <message>
        <source>Show this help.</source>
        <translation>このヘルプを表示します。</translation>
    </message>
    <message>
        <source>Unknown preset &apos;%1&apos; (choose %2)</source>
        <translation>プリセット「%1」はありません（%2 から選んでください）</translation>
    </message>
    <message>
        <source>Unknown mode &apos;%1&apos; (use auto, scan or cel)</source>
        <translation>モード「%1」はありません（auto、scan、cel のいずれか）</translation>
    </message>
    <message>
        <source>Unknown precision &apos;%1&apos; (use fp32 or bf16)</source>
        <translation>精度「%1」はありません（fp32 か bf16）</translation>
    </message>
    <message>
        <source>Folder of the cut&apos;s drawings.</source>
        <translation>カットの絵が入ったフォルダー。</translation>
    </message>
    <message>
        <source>Model file to write (and to resume).</source>
        <translation>書き出すモデルファイル（続きから学習するときはその元）。</translation>
    </message>
    <message>
        <source>Stop this run after M minutes.</source>
        <translation>今回の学習を M 分で止めます。</translation>
    </message>
    <message>
        <source>Train the model to N iterations in total.</source>
        <translation>モデルを通算 N 回の反復まで学習します。</translation>
    </message>
    <message>
        <source>Continue the model file if it exists.</source>
        <translation>モデルファイルがあれば続きから学習します。</translation>
    </message>
    <message>
        <source>Start over even if the model file exists.</source>
        <translation>モデルファイルがあっても最初から学習し直します。</translation>
    </message>
    <message>
        <source>auto, cpu or cuda (default auto).</source>
        <translation>auto、cpu、cuda のいずれか（既定は auto）。</translation>
    </message>
    <message>
        <source>auto, scan (line drawings) or cel (painted); default auto.</source>
        <translation>auto、scan（線画）、cel（彩色済み）のいずれか。既定は auto。</translation>
    </message>
    <message>
        <source>fp32 or bf16 (default: the preset&apos;s).</source>
        <translation>fp32 か bf16（既定はプリセットの設定）。</translation>
    </message>
    <message>
        <source>Compute threads (default: physical cores).</source>
        <translation>計算スレッド数（既定は物理コア数）。</translation>
    </message>
    <message>
        <source>auto, bar, lines, json or none.</source>
        <translation>auto、bar、lines、json、none のいずれか。</translation>
    </message>
    <message>
        <source>Minutes between checkpoints.</source>
        <translation>チェックポイントを保存する間隔（分）。</translation>
    </message>
    <message>
        <source>Train the network on one cut&apos;s own drawings.</source>
        <translation>カット自身の絵でネットワークを学習します。</translation>
    </message>
    <message>
        <source>train needs exactly one CUT folder</source>
        <translation>train には CUT フォルダーを 1 つだけ指定してください</translation>
    </message>
    <message>
        <source>train needs --model FILE</source>
        <translation>train には --model FILE が必要です</translation>
    </message>
    <message>
        <source>Unknown progress style &apos;%1&apos;</source>
        <translation>進捗表示のスタイル「%1」はありません</translation>
    </message>
    <message>
        <source>--minutes needs a positive number</source>
        <translation>--minutes には正の数を指定してください</translation>
    </message>
    <message>
        <source>--iterations needs a positive whole number</source>
        <translation>--iterations には正の整数を指定してください</translation>
    </message>
    <message>
        <source>--threads needs a whole number</source>
        <translation>--threads には整数を指定してください</translation>
    </message>
    <message>
        <source>%1 exists; pass --resume to continue it or --overwrite to start over</source>
        <translation>%1 はすでにあります。続きから学習するなら --resume、最初からやり直すなら --overwrite を指定してください</translation>
    </message>
    <message>
        <source>Training %1 (%2 drawings, %3×%4, %5 mode) with preset %6 on %7</source>
        <translation>%1 を学習します（%2 枚、%3×%4、%5 モード）。プリセット %6、デバイス %7</translation>
    </message>
    <message>
        <source>iteration %1  loss %2  %3 it/s</source>
        <translation>反復 %1  損失 %2  %3 回/秒</translation>
    </message>
    <message>
        <source>train</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>%1; the model is saved in %2 (continue with --resume)</source>
        <translation>%1。モデルは %2 に保存しました（--resume で続きから学習できます）</translation>
    </message>
    <message>
        <source>Model saved to %1</source>
        <translation>モデルを %1 に保存しました</translation>
    </message>
    <message>
        <source>Trained model file.</source>
        <translation>学習済みのモデルファイル。</translation>
    </message>
    <message>
        <source>Folder for the result.</source>
        <translation>結果を書き出すフォルダー。</translation>
    </message>
    <message>
        <source>2 (f+1/2) or 4 (f+1/4, f+1/2, f+3/4); default 4.</source>
        <translation>2（f+1/2）か 4（f+1/4、f+1/2、f+3/4）。既定は 4。</translation>
    </message>
    <message>
        <source>png or tif (16 bit); default png.</source>
        <translation>png か tif（16 ビット）。既定は png。</translation>
    </message>
    <message>
        <source>fp32 or bf16 (default fp32).</source>
        <translation>fp32 か bf16（既定は fp32）。</translation>
    </message>
    <message>
        <source>Tile size in pixels for large drawings (default 1024).</source>
        <translation>大きな絵を分けて処理するときのタイルの大きさ（ピクセル、既定は 1024）。</translation>
    </message>
    <message>
        <source>generate needs exactly one CUT folder</source>
        <translation>generate には CUT フォルダーを 1 つだけ指定してください</translation>
    </message>
    <message>
        <source>--factor must be 2 or 4</source>
        <translation>--factor は 2 か 4 にしてください</translation>
    </message>
    <message>
        <source>--format must be png or tif</source>
        <translation>--format は png か tif にしてください</translation>
    </message>
    <message>
        <source>--precision must be fp32 or bf16</source>
        <translation>--precision は fp32 か bf16 にしてください</translation>
    </message>
    <message>
        <source>--tile needs a size of at least 64 pixels</source>
        <translation>--tile には 64 ピクセル以上の大きさを指定してください</translation>
    </message>
    <message>
        <source>Note: the model was trained on %1×%2 drawings; this cut is %3×%4</source>
        <translation>注意: このモデルは %1×%2 の絵で学習されていますが、このカットは %3×%4 です</translation>
    </message>
    <message>
        <source>generate</source>
        <translation>生成</translation>
    </message>
    <message>
        <source>frame %1/%2</source>
        <translation>フレーム %1/%2</translation>
    </message>
    <message>
        <source>Wrote %1 frames and frames.json to %2</source>
        <translation>%2 に %1 フレームと frames.json を書き出しました</translation>
    </message>
    <message>
        <source>Cannot create a temporary folder for the model: %1</source>
        <translation>モデル用の一時フォルダーを作れません: %1</translation>
    </message>
    <message>
        <source>preset %1 (%2 mode, %3), %4 iterations in %5 s on %6</source>
        <translation>プリセット %1（%2 モード、%3）、%6 で %5 秒間に反復 %4 回</translation>
    </message>
    <message>
        <source>method</source>
        <translation>手法</translation>
    </message>
    <message>
        <source>  CD×1e5  WCD×1e5  CD@.5×1e5    PSNR    SSIM  paper  line gray (target)  ink</source>
        <translation>  CD×1e5  WCD×1e5  CD@.5×1e5    PSNR    SSIM 紙の白      線の濃さ(正解) 墨量</translation>
    </message>
    <message>
        <source>Folder of a sequence&apos;s frames in playback order (optionally with info.json).</source>
        <translation>再生順に並んだシーケンスのフレームのフォルダー（info.json があれば読みます）。</translation>
    </message>
    <message>
        <source>Minutes of training for the model (default 5).</source>
        <translation>モデルの学習時間（分、既定は 5）。</translation>
    </message>
    <message>
        <source>Also write the report as JSON to FILE.</source>
        <translation>結果を JSON でも FILE に書き出します。</translation>
    </message>
    <message>
        <source>2: hold out every second frame; 4: keep every fourth frame and hold out the 1/4, 1/2, 3/4 frames (default 2).</source>
        <translation>2: 1 フレームおきに抜いて検証します。4: 4 フレームごとに残し、1/4・1/2・3/4 のフレームを抜いて検証します（既定は 2）。</translation>
    </message>
    <message>
        <source>Score only the baselines (no training).</source>
        <translation>ベースラインだけを採点します（学習しません）。</translation>
    </message>
    <message>
        <source>Hold-out evaluation: train on part of a real sequence, predict the frames left out, score the model and the baselines.</source>
        <translation>ホールドアウト評価: 実際のシーケンスの一部で学習し、抜いたフレームを予測して、モデルとベースラインを採点します。</translation>
    </message>
    <message>
        <source>evaluate needs exactly one SEQ folder</source>
        <translation>evaluate には SEQ フォルダーを 1 つだけ指定してください</translation>
    </message>
    <message>
        <source>--json: the folder %1 does not exist</source>
        <translation>--json: フォルダー %1 がありません</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n frame(s); holding out frames at factor %2 needs at least %3</source>
        <translation>
            <numerusform>%1 には %n フレームしかありません。倍率 %2 で検証用のフレームを抜くには %3 フレーム以上必要です</numerusform>
        </translation>
    </message>
    <message>
        <source>Sequence %1: %2 frames, %3×%4, %5 (%6)</source>
        <translation>シーケンス %1: %2 フレーム、%3×%4、%5（%6）</translation>
    </message>
    <message>
        <source>line art, judged by CD</source>
        <translation>線画（CD で評価）</translation>
    </message>
    <message>
        <source>colour, judged by PSNR</source>
        <translation>彩色（PSNR で評価）</translation>
    </message>
    <message>
        <source>Cut (factor %1): frames %2; %3 held-out frames</source>
        <translation>カット（倍率 %1）: フレーム %2、検証用 %3 フレーム</translation>
    </message>
    <message numerus="yes">
        <source>The cut of %1 at factor %2 has %n drawing(s); training needs at least 3 (use --factor 2, a longer sequence or --baselines-only)</source>
        <translation>
            <numerusform>倍率 %2 での %1 のカットは %n 枚しかありません。学習には 3 枚以上必要です（--factor 2、もっと長いシーケンス、または --baselines-only を使ってください）</numerusform>
        </translation>
    </message>
    <message>
        <source>Training the model on the %1 cut drawings for %2 min (preset %3, %4 mode, %5)</source>
        <translation>カットの %1 枚でモデルを %2 分学習します（プリセット %3、%4 モード、%5）</translation>
    </message>
    <message>
        <source>score</source>
        <translation>採点</translation>
    </message>
    <message>
        <source>%1 %2/%3</source>
        <translation>%1 %2/%3</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>平均</translation>
    </message>
    <message>
        <source>mean 1/2</source>
        <translation>平均 1/2</translation>
    </message>
    <message>
        <source>mean 1/4,3/4</source>
        <translation>平均 1/4,3/4</translation>
    </message>
    <message>
        <source>Best baseline by %1: %2</source>
        <translation>%1 で最良のベースライン: %2</translation>
    </message>
    <message>
        <source>CD</source>
        <translation>CD</translation>
    </message>
    <message>
        <source>PSNR</source>
        <translation>PSNR</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation>モデル: %1</translation>
    </message>
    <message>
        <source>Model: not trained (--baselines-only)</source>
        <translation>モデル: 学習なし（--baselines-only）</translation>
    </message>
    <message>
        <source>Usage: inbetween farm submit CUT... --out ROOT [--preset P] [--minutes M | --iterations N]
                          [--partition NAME] [--gpus-per-job N] [--factor 2|4] [--dry-run]
       inbetween farm status ROOT [--json]
       inbetween farm run-task ROOT INDEX   (what each Slurm array task runs)

Run &apos;inbetween farm COMMAND --help&apos; for the options of a command.</source>
        <translation>使い方: inbetween farm submit CUT... --out ROOT [--preset P] [--minutes M | --iterations N]
                           [--partition NAME] [--gpus-per-job N] [--factor 2|4] [--dry-run]
        inbetween farm status ROOT [--json]
        inbetween farm run-task ROOT INDEX   （Slurm の各アレイタスクが実行するもの）

各コマンドのオプションは &apos;inbetween farm COMMAND --help&apos; で表示されます。</translation>
    </message>
    <message>
        <source>Cannot create %1</source>
        <translation>%1 を作れません</translation>
    </message>
    <message>
        <source>Folders of the cuts&apos; drawings.</source>
        <translation>各カットの絵のフォルダー。</translation>
    </message>
    <message>
        <source>Episode folder on the filesystem shared with the nodes.</source>
        <translation>ノードと共有しているファイルシステム上の話数フォルダー。</translation>
    </message>
    <message>
        <source>Training budget of each cut in minutes, over all its runs (default 60 unless --iterations).</source>
        <translation>各カットの学習時間（分、全実行の合計。--iterations がなければ既定は 60）。</translation>
    </message>
    <message>
        <source>Train each cut to N iterations.</source>
        <translation>各カットを N 回の反復まで学習します。</translation>
    </message>
    <message>
        <source>2 or 4 (default 4).</source>
        <translation>2 か 4（既定は 4）。</translation>
    </message>
    <message>
        <source>Slurm partition (default: the cluster&apos;s).</source>
        <translation>Slurm のパーティション（既定はクラスターの既定）。</translation>
    </message>
    <message>
        <source>GPUs per cut (--gres=gpu:N); trains on CUDA.</source>
        <translation>カットごとの GPU 数（--gres=gpu:N）。CUDA で学習します。</translation>
    </message>
    <message>
        <source>CPU cores per cut (default 4).</source>
        <translation>カットごとの CPU コア数（既定は 4）。</translation>
    </message>
    <message>
        <source>Slurm time limit of one run of a task in minutes; a task that reaches it checkpoints and requeues itself (default: the partition&apos;s).</source>
        <translation>タスク 1 回の実行にかける Slurm の制限時間（分）。制限に達したタスクはチェックポイントを保存して自分を再投入します（既定はパーティションの設定）。</translation>
    </message>
    <message>
        <source>At most N cuts at once (default: no limit).</source>
        <translation>同時に実行するカット数の上限（既定は無制限）。</translation>
    </message>
    <message>
        <source>Slurm job name (default inbetween).</source>
        <translation>Slurm のジョブ名（既定は inbetween）。</translation>
    </message>
    <message>
        <source>Compute threads of a task (default: the CPUs Slurm gives it).</source>
        <translation>タスクの計算スレッド数（既定は Slurm が割り当てた CPU 数）。</translation>
    </message>
    <message>
        <source>auto, cpu or cuda (default auto; cuda with --gpus-per-job).</source>
        <translation>auto、cpu、cuda のいずれか（既定は auto。--gpus-per-job を指定したときは cuda）。</translation>
    </message>
    <message>
        <source>Minutes between checkpoints (default: the preset&apos;s).</source>
        <translation>チェックポイントを保存する間隔（分、既定はプリセットの設定）。</translation>
    </message>
    <message>
        <source>Extra option for sbatch, e.g. --sbatch-option=--account=anim (repeatable).</source>
        <translation>sbatch に渡す追加のオプション。例: --sbatch-option=--account=anim（何度でも指定できます）。</translation>
    </message>
    <message>
        <source>The inbetween binary as the nodes see it (default: this one).</source>
        <translation>ノードから見た inbetween 実行ファイルのパス（既定はこの実行ファイル）。</translation>
    </message>
    <message>
        <source>Write the manifest and the script, do not submit.</source>
        <translation>マニフェストとスクリプトを書き出すだけで、投入はしません。</translation>
    </message>
    <message>
        <source>Train and generate every cut of an episode as one Slurm job array.</source>
        <translation>話数の全カットを 1 つの Slurm ジョブアレイとして学習・生成します。</translation>
    </message>
    <message>
        <source>farm submit needs at least one CUT folder</source>
        <translation>farm submit には CUT フォルダーを 1 つ以上指定してください</translation>
    </message>
    <message>
        <source>farm submit needs --out ROOT</source>
        <translation>farm submit には --out ROOT が必要です</translation>
    </message>
    <message>
        <source>--gpus-per-job needs a whole number</source>
        <translation>--gpus-per-job には整数を指定してください</translation>
    </message>
    <message>
        <source>--cpus-per-job needs a positive whole number</source>
        <translation>--cpus-per-job には正の整数を指定してください</translation>
    </message>
    <message>
        <source>--time-limit needs a positive number of minutes</source>
        <translation>--time-limit には正の分数を指定してください</translation>
    </message>
    <message>
        <source>--max-running needs a positive whole number</source>
        <translation>--max-running には正の整数を指定してください</translation>
    </message>
    <message>
        <source>--device must be auto, cpu or cuda</source>
        <translation>--device は auto、cpu、cuda のいずれかにしてください</translation>
    </message>
    <message>
        <source>%1 is not a folder</source>
        <translation>%1 はフォルダーではありません</translation>
    </message>
    <message>
        <source>%1 is given twice</source>
        <translation>%1 が 2 回指定されています</translation>
    </message>
    <message>
        <source>%1 has %2 drawings; training needs at least 3</source>
        <translation>%1 には絵が %2 枚しかありません。学習には 3 枚以上必要です</translation>
    </message>
    <message>
        <source>%1 already holds another episode (%2 cuts); choose another --out</source>
        <translation>%1 にはすでに別の話数（%2 カット）があります。別の --out を指定してください</translation>
    </message>
    <message>
        <source>Job %1 of this episode is still %2; wait for it or scancel it first</source>
        <translation>この話数のジョブ %1 はまだ %2 です。終わるのを待つか、先に scancel してください</translation>
    </message>
    <message>
        <source>Continuing the episode in %1: finished cuts are kept, the others resume</source>
        <translation>%1 の話数を続けます。終わったカットはそのまま残し、残りは続きから学習します</translation>
    </message>
    <message>
        <source>Wrote %1 cuts to %2 and the job-array script %3 (not submitted). To submit it:
  cd %4 &amp;&amp; sbatch %5</source>
        <translation>%2 に %1 カットとジョブアレイのスクリプト %3 を書き出しました（投入はしていません）。投入するには:
  cd %4 &amp;&amp; sbatch %5</translation>
    </message>
    <message>
        <source>Cannot run sbatch (%1): is this a Slurm submit host? --dry-run writes the script without submitting</source>
        <translation>sbatch を実行できません（%1）。このマシンは Slurm の投入ホストですか？ --dry-run なら投入せずにスクリプトだけを書き出します</translation>
    </message>
    <message>
        <source>sbatch did not answer within two minutes</source>
        <translation>sbatch が 2 分以内に応答しませんでした</translation>
    </message>
    <message>
        <source>sbatch refused the job: %1</source>
        <translation>sbatch がジョブを受け付けませんでした: %1</translation>
    </message>
    <message>
        <source>sbatch answered &apos;%1&apos;, which is not a job id</source>
        <translation>sbatch の応答「%1」はジョブ ID ではありません</translation>
    </message>
    <message>
        <source>Submitted %1 cuts as job array %2. Follow it with: inbetween farm status %3</source>
        <translation>%1 カットをジョブアレイ %2 として投入しました。進み具合は inbetween farm status %3 で確認できます</translation>
    </message>
    <message>
        <source>Episode folder.</source>
        <translation>話数フォルダー。</translation>
    </message>
    <message>
        <source>The cut&apos;s task number (SLURM_ARRAY_TASK_ID).</source>
        <translation>カットのタスク番号（SLURM_ARRAY_TASK_ID）。</translation>
    </message>
    <message>
        <source>Compute threads (default: the episode&apos;s, else the CPUs Slurm gives the task).</source>
        <translation>計算スレッド数（既定は話数の設定、なければ Slurm がタスクに割り当てた CPU 数）。</translation>
    </message>
    <message>
        <source>Seconds between progress lines in train.jsonl (default 5).</source>
        <translation>train.jsonl に進捗を書く間隔（秒、既定は 5）。</translation>
    </message>
    <message>
        <source>Train and generate one cut of an episode (what each Slurm array task runs).</source>
        <translation>話数の 1 カットを学習・生成します（Slurm の各アレイタスクが実行するもの）。</translation>
    </message>
    <message>
        <source>farm run-task needs ROOT and INDEX</source>
        <translation>farm run-task には ROOT と INDEX が必要です</translation>
    </message>
    <message>
        <source>INDEX must be a positive whole number</source>
        <translation>INDEX は正の整数にしてください</translation>
    </message>
    <message>
        <source>inbetween farm: %1</source>
        <translation>inbetween farm: %1</translation>
    </message>
    <message>
        <source>--progress-log-seconds needs a number</source>
        <translation>--progress-log-seconds には数値を指定してください</translation>
    </message>
    <message>
        <source>queued</source>
        <translation>待機中</translation>
    </message>
    <message>
        <source>training</source>
        <translation>学習中</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>中断</translation>
    </message>
    <message>
        <source>requeued</source>
        <translation>再投入</translation>
    </message>
    <message>
        <source>generating</source>
        <translation>生成中</translation>
    </message>
    <message>
        <source>generated</source>
        <translation>生成済み</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>not started</source>
        <translation>未着手</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>開始中</translation>
    </message>
    <message>
        <source>iteration %1%2  loss %3  ETA %4</source>
        <translation>反復 %1%2  損失 %3  残り %4</translation>
    </message>
    <message>
        <source>trained to iteration %1</source>
        <translation>反復 %1 まで学習済み</translation>
    </message>
    <message>
        <source>%1 frames, trained to iteration %2</source>
        <translation>%1 フレーム、反復 %2 まで学習済み</translation>
    </message>
    <message>
        <source>Print one JSON document instead of a table.</source>
        <translation>表の代わりに JSON ドキュメントを 1 つ出力します。</translation>
    </message>
    <message>
        <source>Do not ask squeue/sacct.</source>
        <translation>squeue/sacct に問い合わせません。</translation>
    </message>
    <message>
        <source>Ignored (accepted like the other commands).</source>
        <translation>無視します（他のコマンドと同じく受け付けるだけです）。</translation>
    </message>
    <message>
        <source>Show the state of every cut of an episode.</source>
        <translation>話数の全カットの状態を表示します。</translation>
    </message>
    <message>
        <source>farm status needs ROOT</source>
        <translation>farm status には ROOT が必要です</translation>
    </message>
    <message>
        <source>Episode %1: %2 cuts%3</source>
        <translation>話数 %1: %2 カット%3</translation>
    </message>
    <message>
        <source>, not submitted</source>
        <translation>、未投入</translation>
    </message>
    <message>
        <source>, job %1</source>
        <translation>、ジョブ %1</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>注意: %1</translation>
    </message>
    <message>
        <source>inbetween: unknown farm command &apos;%1&apos;</source>
        <translation>inbetween: farm のコマンド「%1」はありません</translation>
    </message>
    <message>
        <source>Unknown command &apos;%1&apos;.</source>
        <translation>コマンド「%1」はありません。</translation>
    </message>
    <message>
        <source>the task is no longer running (Slurm: %1); it continues from iteration %2 when it runs again</source>
        <translation>タスクはもう動いていません（Slurm: %1）。次に実行すると反復 %2 から続けます</translation>
    </message>
    <message>
        <source>Preset: %1 (default %2).</source>
        <translation>プリセット：%1（既定は %2）。</translation>
    </message>
    <message>
        <source>--checkpoint-minutes needs a number of minutes from %1 (one second) up</source>
        <translation>--checkpoint-minutes には %1 分（1 秒）以上の数値を指定してください</translation>
    </message>
    <message>
        <source>Only frames A to B of the result, counted from 1 (e.g. 5-20).</source>
        <translation>結果のフレーム A から B だけ（1 から数えます。例: 5-20）。</translation>
    </message>
    <message>
        <source>Leave the cut&apos;s own drawings out.</source>
        <translation>カットの元の絵は書き出しません。</translation>
    </message>
    <message>
        <source>Frame rate of the timesheet and previews (default 24).</source>
        <translation>タイムシートとプレビューのフレームレート（既定は 24）。</translation>
    </message>
    <message>
        <source>Where to write the result&apos;s XDTS timesheet (default: next to the export).</source>
        <translation>結果の XDTS タイムシートの書き出し先（既定は書き出したものの隣）。</translation>
    </message>
    <message>
        <source>Do not write a timesheet.</source>
        <translation>タイムシートを書き出しません。</translation>
    </message>
    <message>
        <source>Threads for encoding images (default: physical cores).</source>
        <translation>画像の変換に使うスレッド数（既定は物理コア数）。</translation>
    </message>
    <message>
        <source>Export a generated result as images, a preview and a timesheet.</source>
        <translation>生成した結果を画像、プレビュー、タイムシートとして書き出します。</translation>
    </message>
    <message>
        <source>export needs --out DEST</source>
        <translation>export には --out DEST が必要です</translation>
    </message>
    <message>
        <source>--xdts and --no-xdts exclude each other</source>
        <translation>--xdts と --no-xdts は同時に指定できません</translation>
    </message>
    <message>
        <source>--frames needs a range A-B of frames counted from 1, such as 5-20</source>
        <translation>--frames には 1 から数えたフレームの範囲 A-B を指定してください（例: 5-20）</translation>
    </message>
    <message>
        <source>--fps needs a frame rate from 1 to 240</source>
        <translation>--fps には 1 から 240 のフレームレートを指定してください</translation>
    </message>
    <message>
        <source>--scale needs a number above 0 and at most 1</source>
        <translation>--scale には 0 より大きく 1 以下の数を指定してください</translation>
    </message>
    <message>
        <source>export</source>
        <translation>書き出し</translation>
    </message>
    <message>
        <source>Export cancelled before the timesheet was written; the images are complete</source>
        <translation>タイムシートを書き出す前に書き出しを取り消しました。画像はすべて書き出し済みです</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n frame(s) to %1</source>
        <translation>
            <numerusform>%1 に %n フレームを書き出しました</numerusform>
        </translation>
    </message>
    <message>
        <source>Timesheet: %1</source>
        <translation>タイムシート: %1</translation>
    </message>
    <message>
        <source>Also score the trained model generating in the other precision (fp32 and bf16).</source>
        <translation>学習したモデルをもう一方の精度（fp32 と bf16）で生成したものも採点します。</translation>
    </message>
    <message>
        <source>%1 against %2: CD %3 against %4 (%5 %), PSNR %6 against %7 dB</source>
        <translation>%1 と %2 の比較: CD %3 対 %4（%5 %）、PSNR %6 対 %7 dB</translation>
    </message>
    <message>
        <source>Start a new model from the weights of FILE (another cut&apos;s model of the same preset) instead of random ones.</source>
        <translation>新しいモデルをランダムな重みではなく FILE（同じプリセットの別カットのモデル）の重みから始めます。</translation>
    </message>
    <message>
        <source>--start-from begins a new model; %1 exists and --resume continues it: pass one of the two</source>
        <translation>--start-from は新しいモデルを始めます。%1 は既にあり、--resume はそれを続けます。どちらか一方を指定してください</translation>
    </message>
    <message>
        <source>Start the model from the weights of FILE (a model of the same preset) instead of random ones.</source>
        <translation>モデルをランダムな重みではなく FILE（同じプリセットのモデル）の重みから始めます。</translation>
    </message>
    <message>
        <source>With --motion-only: auto, scan (line drawings) or cel (painted); default auto.</source>
        <translation>--motion-only のとき：auto、scan（線画）、cel（彩色済み）のいずれか。既定は auto。</translation>
    </message>
    <message>
        <source>Generate the inbetweens of a cut with a trained model, or from motion alone.</source>
        <translation>学習済みモデルで、または動きだけから、カットの中割りを生成します。</translation>
    </message>
    <message>
        <source>generate needs --out DIR and either --model FILE or --motion-only</source>
        <translation>generate には --out DIR と、--model FILE または --motion-only のどちらか一方が必要です</translation>
    </message>
    <message>
        <source>From motion alone (%1 mode, no model): %2</source>
        <translation>動きだけから生成（%1 モード、モデルなし）：%2</translation>
    </message>
    <message>
        <source>The network&apos;s correction: CD %1 against %2 for motion alone</source>
        <translation>ネットワークの補正：CD %1（動きだけでは %2）</translation>
    </message>
    <message>
        <source>The network&apos;s correction: PSNR %1 against %2 dB for motion alone (%3 dB)</source>
        <translation>ネットワークの補正：PSNR %1 dB（動きだけでは %2 dB、差 %3 dB）</translation>
    </message>
    <message>
        <source>Score the default preset&apos;s inbetweens from motion alone, with the baselines (no training).</source>
        <translation>既定のプリセットが動きだけから作る中割りを、ベースラインと一緒に採点します（学習しません）。</translation>
    </message>
    <message>
        <source>--baselines-only and --motion-only both leave training out: pass one of the two</source>
        <translation>--baselines-only と --motion-only はどちらも学習を省きます。どちらか一方を指定してください</translation>
    </message>
    <message>
        <source>Motion alone: %1 (not trained, --motion-only)</source>
        <translation>動きだけ：%1（学習なし、--motion-only）</translation>
    </message>
    <message>
        <source>No model: move the drawings along optical flow to each inbetween&apos;s place, as the aligned presets do before their network (seconds, no training).</source>
        <translation>モデルを使わず、aligned 系プリセットがネットワークの前に行うのと同じく、オプティカルフローに沿って絵を各中割りの位置へ移動します（学習なし、数秒）。</translation>
    </message>
    <message>
        <source>%1: the inbetween %2 of column %3 cannot be a file name</source>
        <translation>%1: 列 %3 の中割り %2 はファイル名にできません</translation>
    </message>
    <message>
        <source>%1: columns %2 and %3 both name a different inbetween %4; generate them from sheets of one column each</source>
        <translation>%1: 列 %2 と %3 が別々の中割りを同じ %4 という名前で呼んでいます。1 列ずつのタイムシートから生成してください</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Note: %1 names drawing(s) %2 that %3 does not have; no inbetweens are made next to them</source>
        <translation>注意: %1 には %3 にない絵 %2 があります。その前後の中割りは作りません</translation>
    </message>
    <message>
        <source>--out %1 would replace the timesheet %2 with the result&apos;s; choose another folder</source>
        <translation>--out %1 では読み込んだタイムシート %2 が結果のもので置き換わります。別のフォルダーを選んでください</translation>
    </message>
    <message>
        <source>Cannot create %1: %2</source>
        <translation>%1 を作成できません: %2</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n inbetween(s) and the timesheet %1 to %2</source>
        <translation>
            <numerusform>%n 枚の中割りとタイムシート %1 を %2 に書き出しました</numerusform>
        </translation>
    </message>
    <message>
        <source>Follow this XDTS timesheet: inbetweens only between the drawings it changes between (never across a hold), or exactly at its ○ marks. Writes each inbetween named as the result&apos;s timesheet names it (1b.png ...) and that timesheet, instead of the ×factor sequence.</source>
        <translation>この XDTS タイムシートに従います: 列で絵が替わるところの間にだけ中割りを作り（止めをまたがない）、○ 印があればその印の分だけを作ります。×倍の連番の代わりに、結果のタイムシートが付ける名前（1b.png …）で各中割りを書き、そのタイムシートも書き出します。</translation>
    </message>
    <message>
        <source>Usage: inbetween COMMAND [OPTIONS]

Commands:
  train CUT --model FILE [--preset P] [--minutes M | --iterations N] [--resume] [--device D]
  generate CUT --model FILE --out DIR [--factor 2|4] [--timesheet FILE.xdts]
  export RESULT --out DEST [--format png|tif|apng|mp4] [--frames A-B] [--xdts FILE]
  evaluate SEQ [--minutes M] [--preset P]
  farm submit|status ...   (train a whole episode through Slurm)

Run &apos;inbetween COMMAND --help&apos; for the options of a command.</source>
        <translation>使い方: inbetween COMMAND [OPTIONS]

コマンド:
  train CUT --model FILE [--preset P] [--minutes M | --iterations N] [--resume] [--device D]
  generate CUT --model FILE --out DIR [--factor 2|4] [--timesheet FILE.xdts]
  export RESULT --out DEST [--format png|tif|apng|mp4] [--frames A-B] [--xdts FILE]
  evaluate SEQ [--minutes M] [--preset P]
  farm submit|status ...   （Slurm で話数をまるごと学習）

各コマンドのオプションは &apos;inbetween COMMAND --help&apos; で表示されます。</translation>
    </message>
    <message>
        <source>Write the ×factor sequence and also the inbetweens this XDTS timesheet needs beyond it (between drawings its columns jump between, at quarters the factor skips), in extra/, as the window keeps a result: the folder then opens in the window with that timing.</source>
        <translation>×倍率の連番に加えて、この XDTS タイムシートが連番以外に必要とする中割り（列が飛ぶ絵の間、倍率にない 1/4 位置）を、ウィンドウが結果を保存するのと同じ形で extra/ に書き出します。フォルダーはそのタイミングのままウィンドウで開けます。</translation>
    </message>
    <message>
        <source>--timesheet and --with-timesheet cannot be used together</source>
        <translation>--timesheet と --with-timesheet は同時に使えません</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1 frames, frames.json and %n inbetween(s) for the timesheet %2 to %3</source>
        <translation>
            <numerusform>%1 フレーム、frames.json と、タイムシート %2 のための %n 枚の中割りを %3 に書き出しました</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: nothing has been generated for this cut yet</source>
        <translation>%1: このカットはまだ何も生成されていません</translation>
    </message>
    <message numerus="yes">
        <source>--column %1: the timesheet of %2 has %n column(s)</source>
        <translation>
            <numerusform>--column %1: %2 のタイムシートの列は %n 列です</numerusform>
        </translation>
    </message>
    <message>
        <source>Folder written by &apos;inbetween generate&apos; (with frames.json), or a cut&apos;s project file (.ibproj) to export as its timesheet times it.</source>
        <translation>「inbetween generate」が書き出したフォルダー（frames.json 付き）、またはタイムシートどおりに書き出すカットのプロジェクトファイル（.ibproj）。</translation>
    </message>
    <message>
        <source>With a project: one file per drawing where it starts, instead of one per frame (holds repeated).</source>
        <translation>プロジェクトの場合：1 フレームに 1 ファイル（止めは繰り返し）ではなく、絵ごとに 1 ファイル（絵が始まる位置）。</translation>
    </message>
    <message>
        <source>With a project: the timesheet column to export, counted from 1 (default 1).</source>
        <translation>プロジェクトの場合：書き出すタイムシートの列（1 から数える。既定は 1）。</translation>
    </message>
    <message>
        <source>export needs exactly one RESULT folder or project file</source>
        <translation>export には RESULT のフォルダーかプロジェクトファイルがちょうど 1 つ必要です</translation>
    </message>
    <message>
        <source>--per-drawing and --column need a project file (.ibproj) as RESULT</source>
        <translation>--per-drawing と --column には RESULT としてプロジェクトファイル（.ibproj）が必要です</translation>
    </message>
    <message>
        <source>--column needs a whole number</source>
        <translation>--column には整数が必要です</translation>
    </message>
    <message>
        <source>png, tif and apng: white paper as transparency, for line art over colour (pale paint turns partly transparent too).</source>
        <translation>png・tif・apng: 紙の白を透明にする。色や背景に重ねる線画用（淡い塗りも半透明になる）。</translation>
    </message>
    <message>
        <source>The drawings are pixel art enlarged %1×: each inbetween is averaged over its %1×%1 blocks</source>
        <translation>絵は %1 倍に拡大したドット絵です。中割りは %1×%1 のブロックごとに平均します</translation>
    </message>
    <message>
        <source>Pixel art enlarged %1×: each inbetween is averaged over its %1×%1 blocks</source>
        <translation>%1 倍に拡大したドット絵: 中割りは %1×%1 のブロックごとに平均</translation>
    </message>
    <message>
        <source>Image sequence file names: PREFIX_0001.png ... (default frame; with --numbering drawing the column&apos;s name).</source>
        <translation>連番画像のファイル名：PREFIX_0001.png …（既定は frame。--numbering drawing のときは列の名前）。</translation>
    </message>
    <message>
        <source>consecutive (0001, 0002, ...), position (each frame&apos;s place in the result) or drawing (each drawing once, named as the timesheet names it: A_0003.png, A_0003b.png); default consecutive.</source>
        <translation>consecutive（0001、0002、…）、position（結果の中での各フレームの位置）または drawing（各絵を一度ずつ、タイムシートの絵の名前で：A_0003.png、A_0003b.png）。既定は consecutive。</translation>
    </message>
    <message>
        <source>--numbering must be consecutive, position or drawing</source>
        <translation>--numbering には consecutive、position、drawing のいずれかを指定してください</translation>
    </message>
    <message>
        <source>Folder for an image sequence; the file for apng, gif or mp4.</source>
        <translation>連番画像ならフォルダー、apng・gif・mp4 ならファイル。</translation>
    </message>
    <message>
        <source>png, tif (16 bit), apng, gif (256 colours a frame) or mp4; default png.</source>
        <translation>png、tif（16 ビット）、apng、gif（1 フレーム 256 色）または mp4。既定は png。</translation>
    </message>
    <message>
        <source>apng, gif and mp4: scale of the preview, above 0 up to 1 (default 1).</source>
        <translation>apng・gif・mp4: プレビューの縮尺。0 より大きく 1 以下（既定 1）。</translation>
    </message>
    <message>
        <source>--format must be png, tif, apng, gif or mp4</source>
        <translation>--format は png、tif、apng、gif、mp4 のいずれかにしてください</translation>
    </message>
    <message>
        <source>Start a new model from random weights also on a line-art cut too short to check a correction learned from it, where it would start from the line-art model shipped with the app.</source>
        <translation>学んだ補正を確かめられないほど短い線画のカットでも、アプリ付属の線画モデルではなくランダムな重みから新しいモデルを始めます。</translation>
    </message>
    <message>
        <source>--start-from and --random-weights are two starts: pass one of the two</source>
        <translation>--start-from と --random-weights はどちらも開始の指定です。どちらか一方だけを指定してください</translation>
    </message>
    <message>
        <source>Start from random weights also where a short line-art cut would start from the line-art model shipped with the app.</source>
        <translation>短い線画のカットでも、アプリ付属の線画モデルではなくランダムな重みから始めます。</translation>
    </message>
    <message>
        <source>Random seed of the training (default 1).</source>
        <translation>学習の乱数シード（既定は 1）。</translation>
    </message>
    <message>
        <source>--seed needs a whole number from 0 up, not &quot;%1&quot;</source>
        <translation>--seed には 0 以上の整数を指定してください（「%1」は使えません）</translation>
    </message>
</context>
<context>
    <name>Cut</name>
    <message>
        <source>%1 is not a folder</source>
        <translation>%1 はフォルダーではありません</translation>
    </message>
    <message>
        <source>Cannot list %1: %2</source>
        <translation>%1 の中身を一覧できません: %2</translation>
    </message>
    <message>
        <source>%1 holds no drawings (PNG, TIFF, JPEG or BMP)</source>
        <translation>%1 には絵（PNG、TIFF、JPEG、BMP）がありません</translation>
    </message>
    <message>
        <source>Drawings differ in size: %1 is %2×%3 but %4 is %5×%6. All drawings of a cut must have the same size.</source>
        <translation>絵の大きさが揃っていません。%1 は %2×%3 ですが、%4 は %5×%6 です。カットの絵はすべて同じ大きさにしてください。</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n drawing(s); training needs at least 3, because the network learns from triplets (two drawings and the one between them).</source>
        <translation>
            <numerusform>%1 には絵が %n 枚しかありません。ネットワークは 3 枚組（2 枚の絵とその間の 1 枚）から学習するので、3 枚以上必要です。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Device</name>
    <message>
        <source>--device cuda: this LibTorch build has no CUDA support or no GPU is present</source>
        <translation>--device cuda: この LibTorch は CUDA に対応していないか、GPU がありません</translation>
    </message>
    <message>
        <source>Unknown device &apos;%1&apos; (use auto, cpu or cuda)</source>
        <translation>デバイス「%1」はありません（auto、cpu、cuda のいずれか）</translation>
    </message>
</context>
<context>
    <name>Evaluation</name>
    <message>
        <source>%1 has no &quot;style&quot; text (%2); judging the drawings instead</source>
        <translation>%1 に &quot;style&quot; の文字列がありません（%2）。代わりに絵から判断します</translation>
    </message>
    <message>
        <source>no such field</source>
        <translation>項目がありません</translation>
    </message>
    <message>
        <source>Cannot read %1 (%2); judging the drawings instead</source>
        <translation>%1 を読み込めません（%2）。代わりに絵から判断します</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) leave no frame to hold out at factor %1; the sequence needs at least %2 frames</source>
        <translation>
            <numerusform>%n フレームでは、倍率 %1 で検証用に抜けるフレームがありません。シーケンスには %2 フレーム以上必要です</numerusform>
        </translation>
    </message>
    <message>
        <source>The frames of a sequence must all be RGB drawings of one size</source>
        <translation>シーケンスのフレームは、すべて同じ大きさの RGB の絵にしてください</translation>
    </message>
    <message>
        <source>The hold-out split does not fit a sequence of %1 frames</source>
        <translation>検証用の分け方が %1 フレームのシーケンスに合いません</translation>
    </message>
    <message>
        <source>Evaluation cancelled</source>
        <translation>評価を取り消しました</translation>
    </message>
    <message>
        <source>%1 made %2 inbetweens between frames %3 and %4; %5 were expected</source>
        <translation>%1 はフレーム %3 と %4 の間に中割りを %2 枚作りましたが、%5 枚のはずでした</translation>
    </message>
    <message>
        <source>%1 returned an image of the wrong size or type</source>
        <translation>%1 が返した画像の大きさか種類が正しくありません</translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <source>Nothing to export: the result has no frames.</source>
        <translation>書き出すものがありません。結果にフレームがありません。</translation>
    </message>
    <message>
        <source>The frame range %1–%2 is not within the result&apos;s frames 1–%3.</source>
        <translation>フレーム範囲 %1–%2 が、結果のフレーム 1–%3 に収まっていません。</translation>
    </message>
    <message>
        <source>Nothing to export: frames %1–%2 are all original drawings and originals are left out.</source>
        <translation>書き出すものがありません。フレーム %1–%2 はすべて元の絵で、元の絵は書き出さない設定になっています。</translation>
    </message>
    <message>
        <source>No destination was given for the export.</source>
        <translation>書き出し先が指定されていません。</translation>
    </message>
    <message>
        <source>An image sequence is written as PNG or TIFF, not as “%1”.</source>
        <translation>連番画像は PNG か TIFF で書き出します（「%1」では書き出せません）。</translation>
    </message>
    <message>
        <source>The file name prefix “%1” may not contain a folder.</source>
        <translation>ファイル名の接頭辞「%1」にフォルダーは含められません。</translation>
    </message>
    <message>
        <source>The frame rate must be between 0 and 1000 frames per second, not %1.</source>
        <translation>フレームレートは 0〜1000 fps にしてください（%1 になっています）。</translation>
    </message>
    <message>
        <source>The preview scale must be more than 0 and at most 1, not %1.</source>
        <translation>プレビューの縮尺は 0 より大きく 1 以下にしてください（%1 になっています）。</translation>
    </message>
    <message>
        <source>%1 is a folder; give the name of the file to write.</source>
        <translation>%1 はフォルダーです。書き出すファイルの名前を指定してください。</translation>
    </message>
    <message>
        <source>Frame %1 is not an RGB drawing (%2 channels).</source>
        <translation>フレーム %1 は RGB の絵ではありません（%2 チャンネル）。</translation>
    </message>
    <message>
        <source>Frame %1 has neither pixels nor a file.</source>
        <translation>フレーム %1 には画素もファイルもありません。</translation>
    </message>
    <message>
        <source>Export cancelled; earlier files are unchanged.</source>
        <translation>書き出しを取り消しました。以前のファイルはそのままです。</translation>
    </message>
    <message>
        <source>a file of that name is in the way</source>
        <translation>同じ名前のファイルがあります</translation>
    </message>
    <message>
        <source>Cannot create the folder %1: %2</source>
        <translation>フォルダー %1 を作れません: %2</translation>
    </message>
    <message>
        <source>The export stopped: %1 could not be written (%2). Earlier files are unchanged.</source>
        <translation>書き出しを中止しました。%1 を書き込めませんでした（%2）。以前のファイルはそのままです。</translation>
    </message>
    <message numerus="yes">
        <source>Cannot put %1 in place (%2); the %n file(s) before it already hold the new export.</source>
        <translation>
            <numerusform>%1 を所定の場所に置けません（%2）。それより前の %n 個のファイルは、すでに新しい書き出しの内容になっています。</numerusform>
        </translation>
    </message>
    <message>
        <source>Frame %1 is %2×%3 pixels but the first frame is %4×%5; an animation needs frames of one size.</source>
        <translation>フレーム %1 は %2×%3 ピクセルですが、最初のフレームは %4×%5 です。アニメーションのフレームは同じ大きさにしてください。</translation>
    </message>
    <message>
        <source>Cannot encode frame %1 as PNG.</source>
        <translation>フレーム %1 を PNG に変換できません。</translation>
    </message>
    <message>
        <source>Cannot encode frame %1 like the first frame.</source>
        <translation>フレーム %1 を最初のフレームと同じ形式に変換できません。</translation>
    </message>
    <message>
        <source>Cannot export %1: it could not be written (%2). The earlier file is unchanged.</source>
        <translation>%1 を書き出せません。書き込みに失敗しました（%2）。以前のファイルはそのままです。</translation>
    </message>
    <message>
        <source>Cannot put %1 in place: %2</source>
        <translation>%1 を所定の場所に置けません: %2</translation>
    </message>
    <message>
        <source>Cannot write the MP4 video %1: this build of OpenCV has no MPEG-4 (mp4v) encoder. Export an image sequence or an animated PNG instead.</source>
        <translation>MP4 ビデオ %1 を書き出せません。この OpenCV には MPEG-4（mp4v）のエンコーダーがありません。代わりに連番画像かアニメーション PNG で書き出してください。</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 に書き込めません: %2</translation>
    </message>
    <message>
        <source>Frame %1 is %2×%3 pixels but the first frame is %4×%5; a video needs frames of one size.</source>
        <translation>フレーム %1 は %2×%3 ピクセルですが、最初のフレームは %4×%5 です。ビデオのフレームは同じ大きさにしてください。</translation>
    </message>
    <message>
        <source>The MP4 video %1 did not come out whole (%2 of %3 frames readable); the disk may be full. The earlier file is unchanged.</source>
        <translation>MP4 ビデオ %1 が最後まで書き出せていません（%3 フレーム中 %2 フレームしか読めません）。ディスクがいっぱいかもしれません。以前のファイルはそのままです。</translation>
    </message>
    <message>
        <source>Cannot replace %1: %2</source>
        <translation>%1 を置き換えられません: %2</translation>
    </message>
    <message>
        <source>Not enough memory to export %1.</source>
        <translation>%1 を書き出すためのメモリが足りません。</translation>
    </message>
    <message>
        <source>Cannot export %1: %2</source>
        <translation>%1 を書き出せません: %2</translation>
    </message>
    <message>
        <source>Unknown export format.</source>
        <translation>不明な書き出し形式です。</translation>
    </message>
    <message>
        <source>Frame %1 shows drawing %2, which is not in the cut folder</source>
        <translation>フレーム %1 の絵 %2 がカットのフォルダーにありません</translation>
    </message>
    <message>
        <source>Frame %1 (%2) is not generated yet (%3 is missing): generate ×%4 first</source>
        <translation>フレーム %1（%2）はまだ生成されていません（%3 がありません）。先に ×%4 で生成してください</translation>
    </message>
    <message>
        <source>no result folder</source>
        <translation>結果フォルダーなし</translation>
    </message>
    <message>
        <source>An MP4 video cannot have transparent paper; export PNG, TIFF or APNG.</source>
        <translation>MP4 動画では紙を透明にできません。PNG、TIFF または APNG で書き出してください。</translation>
    </message>
    <message>
        <source>Frame %1 shows drawing “%2”, whose name cannot be a file name; number the files instead.</source>
        <translation>フレーム %1 の絵「%2」の名前はファイル名にできません。連番で書き出してください。</translation>
    </message>
    <message>
        <source>Nothing to export: no cell of frames %1–%2 names a drawing.</source>
        <translation>書き出すものがありません。フレーム %1–%2 には絵の入ったセルがありません。</translation>
    </message>
    <message>
        <source>A GIF has no partial transparency, so it cannot have transparent paper; export PNG, TIFF or APNG.</source>
        <translation>GIF は半透明を持てないため、紙を透明にできません。PNG、TIFF または APNG で書き出してください。</translation>
    </message>
    <message>
        <source>A GIF is at most 65535 pixels across; frame %1 is %2×%3. Make the preview smaller.</source>
        <translation>GIF の幅と高さは 65535 ピクセルまでです。フレーム %1 は %2×%3 です。プレビューを小さくしてください。</translation>
    </message>
</context>
<context>
    <name>Farm</name>
    <message>
        <source>%1 is not a valid farm manifest: %2</source>
        <translation>%1 は正しいファームのマニフェストではありません: %2</translation>
    </message>
    <message>
        <source>unknown format</source>
        <translation>不明な形式です</translation>
    </message>
    <message>
        <source>version %1 is not supported (this build reads up to %2)</source>
        <translation>バージョン %1 には対応していません（このビルドが読めるのは %2 までです）</translation>
    </message>
    <message>
        <source>settings out of range</source>
        <translation>設定が範囲外です</translation>
    </message>
    <message>
        <source>no cuts</source>
        <translation>カットがありません</translation>
    </message>
    <message>
        <source>a cut entry is not an object</source>
        <translation>カットの項目がオブジェクトではありません</translation>
    </message>
    <message>
        <source>task numbers must be positive and distinct</source>
        <translation>タスク番号は重複しない正の数にしてください</translation>
    </message>
    <message>
        <source>cut folder &apos;%1&apos; is not a plain, distinct name</source>
        <translation>カットのフォルダー名「%1」は、単純で重複しない名前になっていません</translation>
    </message>
    <message>
        <source>the source of task %1 is not an absolute path</source>
        <translation>タスク %1 の元フォルダーが絶対パスではありません</translation>
    </message>
    <message>
        <source>%1 holds no farm episode (%2 is missing or unreadable)</source>
        <translation>%1 にはファームの話数がありません（%2 がないか、読めません）</translation>
    </message>
    <message>
        <source>%1 is damaged: %2</source>
        <translation>%1 が壊れています: %2</translation>
    </message>
    <message>
        <source>Cannot create %1</source>
        <translation>%1 を作れません</translation>
    </message>
    <message>
        <source>no job was submitted from this folder</source>
        <translation>このフォルダーからはジョブが投入されていません</translation>
    </message>
    <message>
        <source>squeue is not available here; showing what the tasks wrote</source>
        <translation>ここでは squeue を使えません。タスクが書き出した内容を表示します</translation>
    </message>
    <message>
        <source>sacct gave nothing (accounting off?): finished tasks show what they wrote</source>
        <translation>sacct から何も得られません（アカウンティングが無効？）。終わったタスクは書き出した内容を表示します</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 に書き込めません: %2</translation>
    </message>
    <message>
        <source>Task %1 is not part of the episode in %2 (it has %3 cuts)</source>
        <translation>タスク %1 は %2 の話数に含まれていません（%3 カットです）</translation>
    </message>
    <message>
        <source>task %1 (%2): %3</source>
        <translation>タスク %1（%2）: %3</translation>
    </message>
    <message>
        <source>stopped during %1 at iteration %2; continues from its checkpoint when run again</source>
        <translation>%1中、反復 %2 で止まりました。もう一度実行するとチェックポイントから続けます</translation>
    </message>
    <message>
        <source>time limit near during %1: checkpointed at iteration %2; run the task again to continue</source>
        <translation>%1中に制限時間が近づいたため、反復 %2 でチェックポイントを保存しました。続けるにはタスクをもう一度実行してください</translation>
    </message>
    <message>
        <source>time limit near during %1: checkpointed at iteration %2 and requeued</source>
        <translation>%1中に制限時間が近づいたため、反復 %2 でチェックポイントを保存して再投入しました</translation>
    </message>
    <message>
        <source>time limit near during %1: checkpointed at iteration %2, but scontrol requeue failed (%3); submit again to continue</source>
        <translation>%1中に制限時間が近づいたため、反復 %2 でチェックポイントを保存しましたが、scontrol requeue に失敗しました（%3）。続けるにはもう一度投入してください</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>失敗: %1</translation>
    </message>
    <message>
        <source>Task %1 (%2) failed: %3</source>
        <translation>タスク %1（%2）が失敗しました: %3</translation>
    </message>
    <message>
        <source>cannot start %1: %2</source>
        <translation>%1 を起動できません: %2</translation>
    </message>
    <message>
        <source>%1 stopped unexpectedly (killed, or out of memory?)%2</source>
        <translation>%1 が予期せず止まりました（強制終了、またはメモリ不足？）%2</translation>
    </message>
    <message>
        <source>%1 exited with code %2</source>
        <translation>%1 が終了コード %2 で終了しました</translation>
    </message>
    <message>
        <source>already trained and generated; nothing to do</source>
        <translation>学習も生成も済んでいます。することはありません</translation>
    </message>
    <message>
        <source>start-up</source>
        <translation>起動</translation>
    </message>
    <message>
        <source>training, continuing from iteration %1</source>
        <translation>学習中（反復 %1 から続行）</translation>
    </message>
    <message>
        <source>training from scratch</source>
        <translation>学習中（最初から）</translation>
    </message>
    <message>
        <source>training</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>generating ×%1 from iteration %2</source>
        <translation>×%1 を生成中（反復 %2 のモデル）</translation>
    </message>
    <message>
        <source>generation</source>
        <translation>生成</translation>
    </message>
    <message>
        <source>could not write the project file: %1</source>
        <translation>プロジェクトファイルを書き込めませんでした: %1</translation>
    </message>
    <message>
        <source>generated %1 frames</source>
        <translation>%1 フレームを生成しました</translation>
    </message>
    <message>
        <source>A job array needs at least one cut</source>
        <translation>ジョブアレイには 1 つ以上のカットが必要です</translation>
    </message>
    <message>
        <source>Job name &apos;%1&apos; may only hold letters, digits, &apos;_&apos;, &apos;-&apos; and &apos;.&apos;</source>
        <translation>ジョブ名「%1」に使えるのは英字、数字、「_」「-」「.」だけです</translation>
    </message>
    <message>
        <source>Partition &apos;%1&apos; may only hold letters, digits, &apos;_&apos;, &apos;-&apos;, &apos;.&apos; and &apos;,&apos;</source>
        <translation>パーティション名「%1」に使えるのは英字、数字、「_」「-」「.」「,」だけです</translation>
    </message>
    <message>
        <source>CPU, GPU and time values must not be negative</source>
        <translation>CPU、GPU、時間の値を負にはできません</translation>
    </message>
    <message>
        <source>the timesheet of task %1 is not a path</source>
        <translation>タスク %1 のタイムシートがパスではありません</translation>
    </message>
    <message>
        <source>the timesheet of task %1 is not an absolute path</source>
        <translation>タスク %1 のタイムシートが絶対パスではありません</translation>
    </message>
    <message>
        <source>the timesheet %1 changed since the inbetweens were made; generating again</source>
        <translation>中割りを作った後にタイムシート %1 が変わりました。生成し直します</translation>
    </message>
</context>
<context>
    <name>Generation</name>
    <message>
        <source>The factor must be 2 or 4, not %1</source>
        <translation>倍率は 2 か 4 にしてください（%1 になっています）</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n drawing(s); generating inbetweens needs at least 2</source>
        <translation>
            <numerusform>%1 には絵が %n 枚しかありません。中割りの生成には 2 枚以上必要です</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot create the output folder %1: %2</source>
        <translation>出力フォルダー %1 を作れません: %2</translation>
    </message>
    <message>
        <source>Generation cancelled after %1 of %2 frames</source>
        <translation>%2 フレーム中 %1 フレームまでで生成を取り消しました</translation>
    </message>
    <message>
        <source>Out of memory while generating between %1 and %2; use smaller tiles</source>
        <translation>%1 と %2 の間の生成中にメモリが足りなくなりました。タイルを小さくしてください</translation>
    </message>
    <message>
        <source>Generation failed between %1 and %2: %3</source>
        <translation>%1 と %2 の間の生成に失敗しました: %3</translation>
    </message>
    <message>
        <source>%1 holds no complete generated sequence (frames.json is missing); run &apos;inbetween generate&apos; into it first</source>
        <translation>%1 には生成し終えた結果がありません（frames.json がありません）。先にそこへ「inbetween generate」を実行してください</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>%1 を読み込めません: %2</translation>
    </message>
    <message>
        <source>%1 is too large to be a list of frames</source>
        <translation>%1 はフレーム一覧としては大きすぎます</translation>
    </message>
    <message>
        <source>%1 is damaged: %2</source>
        <translation>%1 が壊れています: %2</translation>
    </message>
    <message>
        <source>%1 at byte %2</source>
        <translation>%2 バイト目で %1</translation>
    </message>
    <message>
        <source>it is not a JSON object</source>
        <translation>JSON オブジェクトではありません</translation>
    </message>
    <message>
        <source>&quot;factor&quot; must be 2 or 4</source>
        <translation>「factor」は 2 か 4 でなければなりません</translation>
    </message>
    <message>
        <source>&quot;drawings&quot; must be a whole number from 2 to %1</source>
        <translation>「drawings」は 2 から %1 までの整数でなければなりません</translation>
    </message>
    <message>
        <source>&quot;width&quot; and &quot;height&quot; must be whole numbers from 1 to %1</source>
        <translation>「width」と「height」は 1 から %1 までの整数でなければなりません</translation>
    </message>
    <message>
        <source>&quot;frames&quot; must be a list</source>
        <translation>「frames」はリストでなければなりません</translation>
    </message>
    <message>
        <source>it lists %1 frames; %2 drawings at ×%3 make %4</source>
        <translation>%1 フレームが書かれていますが、%2 枚の絵を ×%3 にすると %4 フレームです</translation>
    </message>
    <message>
        <source>frame %1 has no plain file name</source>
        <translation>フレーム %1 のファイル名が単純な名前になっていません</translation>
    </message>
    <message>
        <source>frame %1 follows no drawing of the cut</source>
        <translation>フレーム %1 はカットのどの絵にも続いていません</translation>
    </message>
    <message>
        <source>frame %1 is not the frame ×%2 puts there</source>
        <translation>フレーム %1 は、×%2 でその位置に来るフレームではありません</translation>
    </message>
    <message>
        <source>%1 lists %2, which is missing</source>
        <translation>%1 に書かれている %2 がありません</translation>
    </message>
    <message numerus="yes">
        <source>Drawings %1 → %2 asked of a cut of %n drawing(s)</source>
        <translation>
            <numerusform>%n 枚のカットに絵 %1 → %2 が求められました</numerusform>
        </translation>
    </message>
    <message>
        <source>Generation cancelled</source>
        <translation>生成を取り消しました</translation>
    </message>
</context>
<context>
    <name>ImageIo</name>
    <message>
        <source>%1 is not a PNG, TIFF, JPEG or BMP image</source>
        <translation>%1 は PNG、TIFF、JPEG、BMP の画像ではありません</translation>
    </message>
    <message>
        <source>%1 is empty (0 bytes)</source>
        <translation>%1 は空です（0 バイト）</translation>
    </message>
    <message>
        <source>%1 holds a %2 image but its name says %3; rename it to match its content</source>
        <translation>%1 の中身は %2 の画像ですが、名前は %3 になっています。中身に合わせて名前を変えてください</translation>
    </message>
    <message>
        <source>%1 is truncated or damaged (the %2 data ends early)</source>
        <translation>%1 は途中で切れているか、壊れています（%2 のデータが途中で終わっています）</translation>
    </message>
    <message>
        <source>%1 is %2×%3 pixels; drawings this large would need about %4 GiB of memory. Scan at a lower resolution (at most %5 megapixels).</source>
        <translation>%1 は %2×%3 ピクセルです。この大きさの絵には約 %4 GiB のメモリが必要です。もっと低い解像度でスキャンしてください（%5 メガピクセルまで）。</translation>
    </message>
    <message>
        <source>%1 has %2 pages; only the first is used</source>
        <translation>%1 には %2 ページあります。最初のページだけを使います</translation>
    </message>
    <message>
        <source>%1 cannot be decoded as %2 (damaged or unsupported variant)</source>
        <translation>%1 を %2 として読み込めません（壊れているか、対応していない種類です）</translation>
    </message>
    <message>
        <source>%1 is too large (%2×%3 pixels)</source>
        <translation>%1 は大きすぎます（%2×%3 ピクセル）</translation>
    </message>
    <message>
        <source>%1 uses an unsupported sample format</source>
        <translation>%1 は対応していないサンプル形式を使っています</translation>
    </message>
    <message>
        <source>%1 has %2 channels; expected gray, RGB or RGBA</source>
        <translation>%1 は %2 チャンネルです。グレー、RGB、RGBA のいずれかにしてください</translation>
    </message>
    <message>
        <source>Cannot encode an image as %1</source>
        <translation>画像を %1 に変換できません</translation>
    </message>
    <message>
        <source>Cannot encode an image as %1: %2</source>
        <translation>画像を %1 に変換できません: %2</translation>
    </message>
</context>
<context>
    <name>Motion</name>
    <message>
        <source>flow on drawings blurred by %1 % of their size</source>
        <translation>画像サイズの %1 % でぼかした動画のオプティカルフロー</translation>
    </message>
    <message>
        <source>flow on distance to the lines</source>
        <translation>線までの距離によるオプティカルフロー</translation>
    </message>
    <message>
        <source>none (drawings held)</source>
        <translation>なし（止め）</translation>
    </message>
    <message>
        <source>%1, blended %2 % with the cross-fade</source>
        <translation>%1、クロスフェードと %2 % 混合</translation>
    </message>
    <message>
        <source>%1, along arcs</source>
        <translation>%1、アーク（前後の原画を通る軌道）に沿って</translation>
    </message>
    <message>
        <source>three flows fused region by region</source>
        <translation>三つのオプティカルフローを領域ごとに合成</translation>
    </message>
</context>
<context>
    <name>PresetText</name>
    <message>
        <source>the paper&apos;s douga setting: full network, 1024×512 crops, batch 13, lr 2e-4</source>
        <translation>論文の動画用の設定。フルサイズのネットワーク、1024×512 の切り出し、バッチ 13、学習率 2e-4</translation>
    </message>
    <message>
        <source>the paper&apos;s cel setting: full network, cel loss weights, batch 13</source>
        <translation>論文のセル用の設定。フルサイズのネットワーク、セル用の損失の重み、バッチ 13</translation>
    </message>
    <message>
        <source>the paper&apos;s douga 2 setting: rotation ±20°, doubled low-res channels, batch 8</source>
        <translation>論文の動画 2 の設定。回転 ±20°、低解像度側のチャンネル 2 倍、バッチ 8</translation>
    </message>
    <message>
        <source>the paper&apos;s method with a quarter-width network, 256×256 crops, batch 4: minutes on a CPU</source>
        <translation>論文の手法を1/4幅のネットワークで：256×256の切り出し、バッチ4、CPUで数分</translation>
    </message>
    <message>
        <source>recommended: drawings moved to the middle along optical flow picked for this cut; the quick network learns a correction, kept only where it helps</source>
        <translation>推奨：このカットに合わせて選んだオプティカルフローで動画を中間位置へ移動し、quick のネットワークが補正を学習（効果がある場合のみ使用）</translation>
    </message>
</context>
<context>
    <name>Project</name>
    <message>
        <source>Cannot open the project %1: %2.</source>
        <translation>プロジェクト %1 を開けません: %2。</translation>
    </message>
    <message>
        <source>“%1” should be %2</source>
        <translation>「%1」は%2である必要があります</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>オブジェクト</translation>
    </message>
    <message>
        <source>a path (text)</source>
        <translation>パス（文字列）</translation>
    </message>
    <message>
        <source>the path “%1” is longer than %2 bytes</source>
        <translation>パス「%1」が %2 バイトより長くなっています</translation>
    </message>
    <message>
        <source>the path “%1” contains a NUL character</source>
        <translation>パス「%1」に NUL 文字が含まれています</translation>
    </message>
    <message>
        <source>a whole number</source>
        <translation>整数</translation>
    </message>
    <message>
        <source>“%1” is %2; it should be a whole number from %3 to %4</source>
        <translation>「%1」が %2 になっています。%3 から %4 までの整数にしてください</translation>
    </message>
    <message>
        <source>no training settings were saved</source>
        <translation>学習設定が保存されていません</translation>
    </message>
    <message>
        <source>Cannot save the project %1: its timesheet is invalid: %2</source>
        <translation>プロジェクト %1 を保存できません。タイムシートが正しくありません: %2</translation>
    </message>
    <message>
        <source>Cannot save the project %1: the factor must be 2 or 4, not %2</source>
        <translation>プロジェクト %1 を保存できません。倍率は 2 か 4 にしてください（%2 になっています）</translation>
    </message>
    <message>
        <source>it is larger than %1 MB</source>
        <translation>%1 MB より大きいファイルです</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>ファイルが空です</translation>
    </message>
    <message>
        <source>the file is damaged or truncated (%1 at byte %2)</source>
        <translation>ファイルが壊れているか、途中で切れています（%2 バイト目で %1）</translation>
    </message>
    <message>
        <source>it is not an Inbetween Studio project</source>
        <translation>中割りスタジオのプロジェクトではありません</translation>
    </message>
    <message>
        <source>it does not say its format version</source>
        <translation>形式のバージョンが書かれていません</translation>
    </message>
    <message>
        <source>it was saved by a newer Inbetween Studio (format %1; this version reads up to %2)</source>
        <translation>新しい中割りスタジオで保存されています（形式 %1。このバージョンが読めるのは %2 までです）</translation>
    </message>
    <message>
        <source>its training settings are invalid (%1)</source>
        <translation>学習設定が正しくありません（%1）</translation>
    </message>
    <message>
        <source>“generated.factor” is 3; it should be 2 or 4</source>
        <translation>「generated.factor」が 3 になっています。2 か 4 にしてください</translation>
    </message>
    <message>
        <source>The backup could not be opened either: %1</source>
        <translation>バックアップも開けませんでした: %1</translation>
    </message>
    <message>
        <source>Opened the backup %1 instead, as it was before the last save. Saving will replace the damaged file.</source>
        <translation>代わりにバックアップ %1（前回保存する前の状態）を開きました。保存すると壊れたファイルを置き換えます。</translation>
    </message>
    <message>
        <source>The project %1 was not saved, because its backup could not be written: %2</source>
        <translation>バックアップを書き込めなかったため、プロジェクト %1 は保存されていません: %2</translation>
    </message>
</context>
<context>
    <name>Timesheet</name>
    <message>
        <source>The result would be %1 frames long, more than the %2 frames a timesheet may have</source>
        <translation>結果が %1 フレームになり、タイムシートの上限 %2 フレームを超えます</translation>
    </message>
    <message>
        <source>The result would have %1 cells, more than the %2 a timesheet may have</source>
        <translation>結果が %1 マスになり、タイムシートの上限 %2 マスを超えます</translation>
    </message>
    <message>
        <source>The factor must be 2 or 4, not %1</source>
        <translation>倍率は 2 か 4 にしてください（%1 になっています）</translation>
    </message>
    <message>
        <source>The frame rate %1 is outside 1 to %2 frames per second</source>
        <translation>フレームレート %1 が 1〜%2 fps の範囲外です</translation>
    </message>
    <message>
        <source>The duration %1 is outside 0 to %2 frames</source>
        <translation>尺 %1 が 0〜%2 フレームの範囲外です</translation>
    </message>
    <message>
        <source>The timesheet has %1 columns; at most %2 are supported</source>
        <translation>タイムシートに %1 列あります。対応しているのは %2 列までです</translation>
    </message>
    <message>
        <source>The timesheet has %1 cells; at most %2 are supported</source>
        <translation>タイムシートに %1 マスあります。対応しているのは %2 マスまでです</translation>
    </message>
    <message>
        <source>Column %1 has %2 cells but the timesheet is %3 frames long</source>
        <translation>列 %1 は %2 マスですが、タイムシートの尺は %3 フレームです</translation>
    </message>
    <message>
        <source>Column %1 names a drawing with more than %2 characters</source>
        <translation>列 %1 に %2 文字を超えるセル番号があります</translation>
    </message>
    <message>
        <source>Frame %1 of column %2</source>
        <translation>%2 列の %1 コマ目</translation>
    </message>
    <message>
        <source>%1: outside the sheet</source>
        <translation>%1: シートの外です</translation>
    </message>
    <message>
        <source>%1: an empty cel, there is no drawing to inbetween from</source>
        <translation>%1: 空セルです。中割りの元になる絵がありません</translation>
    </message>
    <message>
        <source>%1: already a generated inbetween</source>
        <translation>%1: すでに生成された中割りです</translation>
    </message>
    <message>
        <source>%1: drawing %2 starts here; mark a frame it is held on, where the inbetween is to be shown</source>
        <translation>%1: ここから絵 %2 が始まります。中割りを見せたい、絵が止まっているコマに印を付けてください</translation>
    </message>
    <message>
        <source>%1: no other drawing follows drawing %2, so there is nothing to inbetween toward</source>
        <translation>%1: 絵 %2 の後に別の絵がないため、中割りの行き先がありません</translation>
    </message>
    <message>
        <source>The sheet has no column %1</source>
        <translation>シートに %1 列目はありません</translation>
    </message>
</context>
<context>
    <name>Trainer</name>
    <message>
        <source>Training needs at least 3 drawings</source>
        <translation>学習には 3 枚以上の絵が必要です</translation>
    </message>
    <message>
        <source>%1; resuming from the previous checkpoint %2</source>
        <translation>%1。前のチェックポイント %2 から再開します</translation>
    </message>
    <message>
        <source>%1 was trained on %2×%3 drawings but this cut is %4×%5</source>
        <translation>%1 は %2×%3 の絵で学習されていますが、このカットは %4×%5 です</translation>
    </message>
    <message>
        <source>The stored random state could not be restored; augmentation starts a new sequence</source>
        <translation>保存された乱数の状態を復元できませんでした。データ拡張は新しい乱数列で始めます</translation>
    </message>
    <message>
        <source>Training diverged at iteration %1 (the loss is not a number); try a lower learning rate</source>
        <translation>反復 %1 で学習が発散しました（損失が数値ではありません）。学習率を下げてみてください</translation>
    </message>
    <message>
        <source>Training stopped at iteration %1</source>
        <translation>反復 %1 で学習を止めました</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>学習に失敗しました: %1</translation>
    </message>
    <message>
        <source>Training ran out of memory; use a smaller preset or crop</source>
        <translation>学習中にメモリが足りなくなりました。小さいプリセットか切り出しサイズにしてください</translation>
    </message>
    <message>
        <source>Motion for this cut: %1 (picked on its own drawings)</source>
        <translation>このカットの動き：%1（カット自身の動画から選択）</translation>
    </message>
    <message>
        <source>This cut has too few drawings to check the network&apos;s correction on drawings it did not learn; inbetweens come from the drawings moved along the motion</source>
        <translation>このカットは絵の枚数が少なく、学習していない絵でネットワークの補正を確認できません。中割りは、動きに沿って移動した絵から作ります</translation>
    </message>
    <message>
        <source>width %1</source>
        <translation>幅 %1</translation>
    </message>
    <message>
        <source>, low-resolution stream ×%1</source>
        <translation>、低解像度側 ×%1</translation>
    </message>
    <message>
        <source>, output %1</source>
        <translation>、出力 %1</translation>
    </message>
    <message>
        <source>, correcting the first drawing</source>
        <translation>、1 枚目の絵を補正</translation>
    </message>
    <message>
        <source>, erasing misplaced lines of the first drawing</source>
        <translation>、1 枚目の絵のずれた線を消す補正のみ</translation>
    </message>
    <message>
        <source>, correcting the mean</source>
        <translation>、平均を補正</translation>
    </message>
    <message>
        <source>%1 holds a different network (%2) from the one this training uses (%3); start from a model trained with the same preset and drawing mode</source>
        <translation>%1 のネットワーク（%2）はこの学習のもの（%3）と異なります。同じプリセットと描画モードで学習したモデルから始めてください</translation>
    </message>
    <message>
        <source>Starting from the weights of %1</source>
        <translation>%1 の重みから開始します</translation>
    </message>
    <message>
        <source>This cut has too few drawings to check a correction learned from them; the start model, which learned none of them, is checked on them and kept as it is, without training</source>
        <translation>このカットは絵の枚数が少なく、カットから学んだ補正を確かめられません。開始モデルはこのカットの絵を一枚も学んでいないので、その絵で確かめ、学習せずにそのまま残します</translation>
    </message>
    <message>
        <source>Starting from the line-art model shipped with the app (%1), trained beforehand on synthetic drawings</source>
        <translation>アプリ付属の線画モデル（%1、合成した絵であらかじめ学習済み）から始めます</translation>
    </message>
    <message>
        <source>Keeping the weights of iteration %1, the best of the run on the drawings held out of training (%2 against %3 for the last ones)</source>
        <translation>学習から外した原画で最も良かった反復 %1 の重みを使います（最後の重みの %3 に対して %2）</translation>
    </message>
</context>
<context>
    <name>Xdts</name>
    <message>
        <source>Cannot read the timesheet %1: %2.</source>
        <translation>タイムシート %1 を読み込めません: %2。</translation>
    </message>
    <message>
        <source>Cannot read the timesheet in %1: %2.</source>
        <translation>%1 のタイムシートを読み込めません: %2。</translation>
    </message>
    <message>
        <source>should be a whole number</source>
        <translation>は整数にしてください</translation>
    </message>
    <message>
        <source>is %1, not a whole number</source>
        <translation>が %1 で、整数ではありません</translation>
    </message>
    <message>
        <source>is %1, outside the supported range %2 to %3</source>
        <translation>が %1 で、対応している範囲 %2〜%3 の外です</translation>
    </message>
    <message>
        <source>should be a list</source>
        <translation>はリストにしてください</translation>
    </message>
    <message>
        <source>should be an object</source>
        <translation>はオブジェクトにしてください</translation>
    </message>
    <message>
        <source>should be text</source>
        <translation>は文字列にしてください</translation>
    </message>
    <message>
        <source>is longer than %1 characters</source>
        <translation>が %1 文字より長くなっています</translation>
    </message>
    <message>
        <source>it was written in XDTS version %1, and this program reads versions up to %2</source>
        <translation>XDTS バージョン %1 で書かれていますが、このプログラムが読めるのはバージョン %2 までです</translation>
    </message>
    <message>
        <source>it holds no time table</source>
        <translation>タイムテーブルがありません</translation>
    </message>
    <message>
        <source>is %1; a duration cannot be negative</source>
        <translation>が %1 です。尺を負にはできません</translation>
    </message>
    <message>
        <source>is %1 frames, more than the %2 frames supported</source>
        <translation>が %1 フレームで、対応している %2 フレームを超えています</translation>
    </message>
    <message>
        <source>lists %1 columns; at most %2 are supported</source>
        <translation>に %1 列あります。対応しているのは %2 列までです</translation>
    </message>
    <message>
        <source>it has %1 columns of %2 frames, more than the %3 cells supported</source>
        <translation>%2 フレームの列が %1 列あり、対応している %3 マスを超えています</translation>
    </message>
    <message>
        <source>it is larger than %1 MB</source>
        <translation>%1 MB より大きいファイルです</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>ファイルが空です</translation>
    </message>
    <message>
        <source>it is not an XDTS timesheet: its first line should be “%1”</source>
        <translation>XDTS のタイムシートではありません。1 行目は「%1」のはずです</translation>
    </message>
    <message>
        <source>the file ends after its first line</source>
        <translation>ファイルが 1 行目で終わっています</translation>
    </message>
    <message>
        <source>the data is damaged or truncated (%1 at byte %2)</source>
        <translation>データが壊れているか、途中で切れています（%2 バイト目で %1）</translation>
    </message>
    <message>
        <source>the data after the first line is not a JSON object</source>
        <translation>2 行目以降のデータが JSON オブジェクトではありません</translation>
    </message>
    <message>
        <source>Cannot read the timesheet %1: it is larger than %2 MB.</source>
        <translation>タイムシート %1 を読み込めません: %2 MB より大きいファイルです。</translation>
    </message>
    <message>
        <source>Column %1 names a drawing “%2”, which XDTS would read as a symbol</source>
        <translation>列 %1 のセル番号「%2」は、XDTS では記号として読まれてしまいます</translation>
    </message>
    <message>
        <source>Cannot write the timesheet %1: %2.</source>
        <translation>タイムシート %1 を書き出せません: %2。</translation>
    </message>
</context>
<context>
    <name>ib::Application</name>
    <message>
        <source>Inbetweening for animators: train on a cut, generate its inbetweens.</source>
        <translation>アニメーターのための中割りツール。カットの絵で学習し、その中割りを生成します。</translation>
    </message>
    <message>
        <source>A cut folder, drawing files, or an .ibproj project to open.</source>
        <translation>開くカットのフォルダー、絵のファイル、または .ibproj プロジェクト。</translation>
    </message>
    <message>
        <source>Compute threads for training and generation (default: cores − 1).</source>
        <translation>学習と生成の計算スレッド数（既定はコア数 − 1）。</translation>
    </message>
</context>
<context>
    <name>ib::ExportDialog</name>
    <message>
        <source>Export</source>
        <translation>書き出し</translation>
    </message>
    <message>
        <source>Image sequence (PNG)</source>
        <translation>連番画像（PNG）</translation>
    </message>
    <message>
        <source>Image sequence (TIFF, 16 bit)</source>
        <translation>連番画像（TIFF、16 ビット）</translation>
    </message>
    <message>
        <source>Preview video (MP4)</source>
        <translation>プレビュー用ビデオ（MP4）</translation>
    </message>
    <message>
        <source>Animated PNG (APNG)</source>
        <translation>アニメーション PNG（APNG）</translation>
    </message>
    <message>
        <source>Timesheet only (XDTS)</source>
        <translation>タイムシートのみ（XDTS）</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>形式</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>Destination</source>
        <translation>書き出し先</translation>
    </message>
    <message>
        <source>File name prefix</source>
        <translation>ファイル名の接頭辞</translation>
    </message>
    <message>
        <source>Consecutive (0001, 0002, …)</source>
        <translation>連番（0001、0002、…）</translation>
    </message>
    <message>
        <source>Frame position (gaps where frames are left out)</source>
        <translation>フレーム位置（書き出さないフレームは欠番）</translation>
    </message>
    <message>
        <source>Numbering</source>
        <translation>番号の付け方</translation>
    </message>
    <message>
        <source>Include the generated inbetweens</source>
        <translation>生成した中割りを含める</translation>
    </message>
    <message>
        <source>Include the original drawings</source>
        <translation>元の絵を含める</translation>
    </message>
    <message>
        <source>Follow the timesheet (held frames repeated)</source>
        <translation>タイムシートどおり（止めはそのコマ数だけ繰り返す）</translation>
    </message>
    <message>
        <source>One frame per drawing</source>
        <translation>絵 1 枚につき 1 フレーム</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>end</source>
        <translation>最後</translation>
    </message>
    <message>
        <source>to</source>
        <translation>〜</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>範囲</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>フレームレート</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Preview size</source>
        <translation>プレビューの大きさ</translation>
    </message>
    <message>
        <source>Also write the timesheet (XDTS) for CLIP STUDIO PAINT and OpenToonz</source>
        <translation>CLIP STUDIO PAINT と OpenToonz 用のタイムシート（XDTS）も書き出す</translation>
    </message>
    <message>
        <source>Folder for the image sequence</source>
        <translation>連番画像の書き出し先フォルダー</translation>
    </message>
    <message>
        <source>Preview video</source>
        <translation>プレビュー用ビデオ</translation>
    </message>
    <message>
        <source>MP4 video (*.mp4)</source>
        <translation>MP4 ビデオ (*.mp4)</translation>
    </message>
    <message>
        <source>Animated PNG</source>
        <translation>アニメーション PNG</translation>
    </message>
    <message>
        <source>Animated PNG (*.png *.apng)</source>
        <translation>アニメーション PNG (*.png *.apng)</translation>
    </message>
    <message>
        <source>Timesheet</source>
        <translation>タイムシート</translation>
    </message>
    <message>
        <source>XDTS timesheet (*.xdts)</source>
        <translation>XDTS タイムシート (*.xdts)</translation>
    </message>
    <message>
        <source>Files are named %1_0001 … in playback order; they are written under temporary names first, so a failed export leaves earlier files as they were.</source>
        <translation>ファイル名は再生順に %1_0001 … となります。いったん仮の名前で書き出すので、書き出しに失敗しても以前のファイルはそのまま残ります。</translation>
    </message>
    <message>
        <source>Generated drawings are named with letter suffixes (1a, 1b, 1c), which CLIP STUDIO PAINT and OpenToonz read.</source>
        <translation>生成した絵には英字の枝番（1a、1b、1c）が付きます。CLIP STUDIO PAINT と OpenToonz で読めます。</translation>
    </message>
    <message>
        <source>Include the generated inbetweens (the ×%1 result)</source>
        <translation>生成した中割り（×%1 の結果）を含める</translation>
    </message>
    <message>
        <source>Inbetweens &gt; Show the ×2 / ×4 Result picks which result is exported</source>
        <translation>書き出す結果は「中割り &gt; ×2 / ×4 の結果を表示」で選べます</translation>
    </message>
    <message>
        <source>Transparent paper (white becomes alpha; for line art)</source>
        <translation>紙を透明にする（白をアルファに。線画用）</translation>
    </message>
    <message>
        <source>Lines keep their darkness and colour over any background; pale paint becomes partly transparent too, so leave it off for painted cels</source>
        <translation>線はどの背景の上でも濃さと色を保ちます。淡い塗りも半透明になるため、仕上げ済みのセルでは使わないでください</translation>
    </message>
    <message>
        <source>Drawing names from the timesheet (0003, 0003b, …), each once</source>
        <translation>タイムシートの絵の名前（0003、0003b、…）、各絵一度ずつ</translation>
    </message>
    <message>
        <source>Each drawing is written once, named as the timesheet names it (%1_0003, %1_0003b …): the cels the XDTS refers to. They are written under temporary names first, so a failed export leaves earlier files as they were.</source>
        <translation>各絵を一度ずつ、タイムシートの絵の名前（%1_0003、%1_0003b …）で書き出します。XDTS が指すセルです。いったん仮の名前で書き出すので、書き出しに失敗しても以前のファイルはそのまま残ります。</translation>
    </message>
    <message>
        <source>Animated GIF (256 colours, for sharing)</source>
        <translation>アニメーション GIF（256 色、共有用）</translation>
    </message>
    <message>
        <source>Animated GIF</source>
        <translation>アニメーション GIF</translation>
    </message>
    <message>
        <source>Animated GIF (*.gif)</source>
        <translation>アニメーション GIF (*.gif)</translation>
    </message>
</context>
<context>
    <name>ib::ExportWorker</name>
    <message>
        <source>Export failed: %1</source>
        <translation>書き出しに失敗しました: %1</translation>
    </message>
</context>
<context>
    <name>ib::GenerationWorker</name>
    <message>
        <source>Generation failed: %1</source>
        <translation>生成に失敗しました: %1</translation>
    </message>
    <message>
        <source>from motion alone, no model (%1)</source>
        <translation>動きだけから、モデルなし（%1）</translation>
    </message>
    <message>
        <source>with the cut&apos;s model, kept on the drawings&apos; %1×%1 pixel grid</source>
        <translation>カットのモデルで、絵の %1×%1 ドットの格子に合わせて</translation>
    </message>
    <message>
        <source>%1, kept on the drawings&apos; %2×%2 pixel grid</source>
        <translation>%1、絵の %2×%2 ドットの格子に合わせて</translation>
    </message>
</context>
<context>
    <name>ib::MainWindow</name>
    <message>
        <source>%1 holds no drawings (PNG, JPEG, TIFF or BMP)</source>
        <translation>%1 には絵（PNG、JPEG、TIFF、BMP）がありません</translation>
    </message>
    <message>
        <source>Inbetween Studio</source>
        <translation>中割りスタジオ</translation>
    </message>
    <message>
        <source>Model saved at iteration %1</source>
        <translation>反復 %1 でモデルを保存しました</translation>
    </message>
    <message>
        <source>Generating %v/%m</source>
        <translation>生成中 %v/%m</translation>
    </message>
    <message>
        <source>Exporting %v/%m</source>
        <translation>書き出し中 %v/%m</translation>
    </message>
    <message>
        <source>Timesheet</source>
        <translation>タイムシート</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>Onion Skin</source>
        <translation>オニオンスキン</translation>
    </message>
    <message>
        <source>&amp;Open Cut…</source>
        <translation>カットを開く(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a cut (a folder of drawings)</source>
        <translation>カット（絵のフォルダー）を開く</translation>
    </message>
    <message>
        <source>Open &amp;Project…</source>
        <translation>プロジェクトを開く(&amp;P)…</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>プロジェクトを開く</translation>
    </message>
    <message>
        <source>Inbetween Studio projects (*.ibproj)</source>
        <translation>中割りスタジオのプロジェクト (*.ibproj)</translation>
    </message>
    <message>
        <source>Open &amp;Sample Cut</source>
        <translation>サンプルカットを開く(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Import Timesheet (XDTS)…</source>
        <translation>タイムシート（XDTS）を読み込む(&amp;I)…</translation>
    </message>
    <message>
        <source>XDTS timesheets (*.xdts)</source>
        <translation>XDTS タイムシート (*.xdts)</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>プロジェクトを保存(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>書き出し(&amp;E)…</translation>
    </message>
    <message>
        <source>Pre&amp;ferences…</source>
        <translation>環境設定(&amp;F)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Play / Stop</source>
        <translation>再生/停止(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Loop</source>
        <translation>ループ再生(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>次のフレーム(&amp;N)</translation>
    </message>
    <message>
        <source>P&amp;revious Frame</source>
        <translation>前のフレーム(&amp;R)</translation>
    </message>
    <message>
        <source>Next &amp;Drawing</source>
        <translation>次の絵(&amp;D)</translation>
    </message>
    <message>
        <source>Previous D&amp;rawing</source>
        <translation>前の絵(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;First Frame</source>
        <translation>最初のフレーム(&amp;F)</translation>
    </message>
    <message>
        <source>L&amp;ast Frame</source>
        <translation>最後のフレーム(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Onion Skin</source>
        <translation>オニオンスキン(&amp;O)</translation>
    </message>
    <message>
        <source>Show &amp;Generated</source>
        <translation>生成した中割りを表示(&amp;G)</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>拡大(&amp;I)</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>縮小(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>ウィンドウに合わせる(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels (100 %)</source>
        <translation>実際のピクセル（100 %）(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Checkerboard Background</source>
        <translation>市松模様の背景(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Paper Background</source>
        <translation>紙の背景(&amp;P)</translation>
    </message>
    <message>
        <source>Paper &amp;Colour…</source>
        <translation>紙の色(&amp;C)…</translation>
    </message>
    <message>
        <source>On &amp;Ones</source>
        <translation>1コマ打ち(&amp;O)</translation>
    </message>
    <message>
        <source>On &amp;Twos</source>
        <translation>2コマ打ち(&amp;T)</translation>
    </message>
    <message>
        <source>On T&amp;hrees</source>
        <translation>3コマ打ち(&amp;H)</translation>
    </message>
    <message>
        <source>Generate ×&amp;2</source>
        <translation>×2 で生成(&amp;2)</translation>
    </message>
    <message>
        <source>Generate ×&amp;4</source>
        <translation>×4 で生成(&amp;4)</translation>
    </message>
    <message>
        <source>&amp;Cancel Generation</source>
        <translation>生成を中止(&amp;C)</translation>
    </message>
    <message>
        <source>Discard the Model and Start &amp;Over…</source>
        <translation>モデルを破棄して最初から学習(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;About Inbetween Studio</source>
        <translation>中割りスタジオについて(&amp;A)</translation>
    </message>
    <message>
        <source>About Inbetween Studio</source>
        <translation>中割りスタジオについて</translation>
    </message>
    <message>
        <source>&lt;b&gt;Inbetween Studio&lt;/b&gt; %1&lt;br&gt;Trains a network on one cut&apos;s own drawings and makes its inbetweens (Yagi, 2017).</source>
        <translation>&lt;b&gt;中割りスタジオ&lt;/b&gt;（Inbetween Studio）%1&lt;br&gt;カット自身の絵でネットワークを学習し、その中割りを作ります（Yagi, 2017）。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近開いたカット(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>再生(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Timing</source>
        <translation>タイミング(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Inbetweens</source>
        <translation>中割り(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>メイン</translation>
    </message>
    <message>
        <source>The sample cut is not installed (looked in share/inbetween-studio/sample_cut)</source>
        <translation>サンプルカットがインストールされていません（share/inbetween-studio/sample_cut を探しました）</translation>
    </message>
    <message>
        <source>Open Sample Cut</source>
        <translation>サンプルカットを開く</translation>
    </message>
    <message>
        <source>%1 does not exist</source>
        <translation>%1 がありません</translation>
    </message>
    <message>
        <source>Still opening the previous cut</source>
        <translation>前のカットをまだ開いています</translation>
    </message>
    <message>
        <source>Stop training and generation before opening another cut</source>
        <translation>別のカットを開く前に、学習と生成を止めてください</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 を開いています…</translation>
    </message>
    <message>
        <source>Cannot open the cut</source>
        <translation>カットを開けません</translation>
    </message>
    <message>
        <source>A saved model (iteration %1) can be continued or used to generate</source>
        <translation>保存済みのモデル（反復 %1）があります。続きから学習することも、生成に使うこともできます</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n drawing(s), %2×%3</source>
        <translation>
            <numerusform>%1: %n 枚、%2×%3</numerusform>
        </translation>
    </message>
    <message>
        <source>, timing from %1</source>
        <translation>、タイミングは %1</translation>
    </message>
    <message>
        <source>Project restored from its backup</source>
        <translation>プロジェクトをバックアップから復元しました</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Cannot read the timesheet</source>
        <translation>タイムシートを読み込めません</translation>
    </message>
    <message>
        <source>Timing from %1</source>
        <translation>タイミングを %1 から読み込みました</translation>
    </message>
    <message>
        <source>Replace the timing?</source>
        <translation>タイミングを置き換えますか？</translation>
    </message>
    <message numerus="yes">
        <source>The timing comes from %1. Replace it by one drawing every %n frame(s)?</source>
        <translation>
            <numerusform>今のタイミングは %1 のものです。%nコマ打ちに置き換えますか？</numerusform>
        </translation>
    </message>
    <message>
        <source>No recent cuts</source>
        <translation>最近開いたカットはありません</translation>
    </message>
    <message>
        <source>Clear the List</source>
        <translation>一覧を消去</translation>
    </message>
    <message>
        <source>  ·  empty cel</source>
        <translation>  ·  空セル</translation>
    </message>
    <message>
        <source>  (generated, %1 → %2)</source>
        <translation>  （中割り、%1 → %2）</translation>
    </message>
    <message>
        <source>  (not generated yet)</source>
        <translation>  （未生成）</translation>
    </message>
    <message>
        <source>  (no such drawing in the cut)</source>
        <translation>  （カットにない絵）</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>停止(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>再生(&amp;P)</translation>
    </message>
    <message>
        <source>Paper colour</source>
        <translation>紙の色</translation>
    </message>
    <message>
        <source>No cut</source>
        <translation>カットなし</translation>
    </message>
    <message>
        <source>frame %1 of %2 (%3) · %4 fps · cache %5 MiB</source>
        <translation>フレーム %1/%2（%3）· %4 fps · キャッシュ %5 MiB</translation>
    </message>
    <message>
        <source>%1 — Inbetween Studio</source>
        <translation>%1 — 中割りスタジオ</translation>
    </message>
    <message>
        <source>Open a cut first</source>
        <translation>先にカットを開いてください</translation>
    </message>
    <message>
        <source>Continuing the saved model…</source>
        <translation>保存済みのモデルの続きから学習しています…</translation>
    </message>
    <message>
        <source>Training started</source>
        <translation>学習を始めました</translation>
    </message>
    <message>
        <source>Training finished at iteration %1; the model is saved</source>
        <translation>反復 %1 で学習が終わりました。モデルは保存済みです</translation>
    </message>
    <message>
        <source>Training stopped at iteration %1; the model is saved (Continue picks it up)</source>
        <translation>反復 %1 で学習を止めました。モデルは保存済みです（「続ける」で再開できます）</translation>
    </message>
    <message>
        <source>Start over?</source>
        <translation>最初からやり直しますか？</translation>
    </message>
    <message>
        <source>Delete the trained model of this cut? Generated frames stay until you generate again.</source>
        <translation>このカットの学習済みモデルを削除しますか？ 生成したフレームは、もう一度生成するまで残ります。</translation>
    </message>
    <message>
        <source>The model was deleted; Start trains a new one</source>
        <translation>モデルを削除しました。「開始」で新しく学習します</translation>
    </message>
    <message>
        <source>Generating inbetweens needs at least 2 drawings</source>
        <translation>中割りの生成には 2 枚以上の絵が必要です</translation>
    </message>
    <message>
        <source>Generating…</source>
        <translation>生成中…</translation>
    </message>
    <message>
        <source>Generating ×%1 with the model saved at %2</source>
        <translation>%2 に保存したモデルで ×%1 を生成しています</translation>
    </message>
    <message numerus="yes">
        <source>Generated ×%1: %n frame(s) in %2</source>
        <translation>
            <numerusform>×%1 を生成しました: %n フレーム、%2</numerusform>
        </translation>
    </message>
    <message>
        <source>Generation cancelled</source>
        <translation>生成を取り消しました</translation>
    </message>
    <message>
        <source>Generation failed</source>
        <translation>生成に失敗しました</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>書き出せません</translation>
    </message>
    <message>
        <source>An export is already running</source>
        <translation>すでに書き出し中です</translation>
    </message>
    <message>
        <source>Choose where to export</source>
        <translation>書き出し先を選んでください</translation>
    </message>
    <message>
        <source>The timesheet has no columns</source>
        <translation>タイムシートに列がありません</translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation>書き出し中…</translation>
    </message>
    <message>
        <source>Exporting to %1…</source>
        <translation>%1 に書き出しています…</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n file(s)</source>
        <translation>
            <numerusform>%n 個のファイルを書き出しました</numerusform>
        </translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>書き出しに失敗しました</translation>
    </message>
    <message>
        <source>Cannot save the project: %1</source>
        <translation>プロジェクトを保存できません: %1</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>環境設定</translation>
    </message>
    <message>
        <source> MiB</source>
        <translation> MiB</translation>
    </message>
    <message>
        <source>Memory for decoded frames around the playhead. A 1754×1240 frame takes about 8.3 MiB.</source>
        <translation>再生位置の前後のフレームを展開しておくメモリ。1754×1240 のフレーム 1 枚で約 8.3 MiB です。</translation>
    </message>
    <message>
        <source>Frame cache</source>
        <translation>フレームキャッシュ</translation>
    </message>
    <message>
        <source>Training is running</source>
        <translation>学習中です</translation>
    </message>
    <message>
        <source>Stop training, save the model and close? Training can be continued when you open this cut again.</source>
        <translation>学習を止め、モデルを保存して閉じますか？ このカットをもう一度開けば、続きから学習できます。</translation>
    </message>
    <message>
        <source>Cancel the work in progress and close?</source>
        <translation>実行中の処理を取り消して閉じますか？</translation>
    </message>
    <message>
        <source>Stop and Close</source>
        <translation>止めて閉じる</translation>
    </message>
    <message>
        <source>Saving the model before closing…</source>
        <translation>閉じる前にモデルを保存しています…</translation>
    </message>
    <message>
        <source>Show the ×%1 Result</source>
        <translation>×%1 の結果を表示</translation>
    </message>
    <message numerus="yes">
        <source>Showing the ×%1 result (%n generated frame(s))</source>
        <translation>
            <numerusform>×%1 の結果を表示しています（生成したフレーム %n 枚）</numerusform>
        </translation>
    </message>
    <message>
        <source>System default</source>
        <translation>システムの設定に従う</translation>
    </message>
    <message>
        <source>Takes effect the next time the application starts.</source>
        <translation>次回の起動時に反映されます。</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>言語</translation>
    </message>
    <message>
        <source>The language changes the next time Inbetween Studio starts.</source>
        <translation>言語は中割りスタジオの次回起動時に切り替わります。</translation>
    </message>
    <message>
        <source>Cancel E&amp;xport</source>
        <translation>書き出しを中止(&amp;X)</translation>
    </message>
    <message>
        <source>With the model trained on this cut</source>
        <translation>このカットで学習したモデルで生成</translation>
    </message>
    <message numerus="yes">
        <source>Generated ×%1 %3: %n frame(s) in %2</source>
        <translation>
            <numerusform>×%1 を生成しました（%3）: %n フレーム、%2</numerusform>
        </translation>
    </message>
    <message>
        <source>No model yet: the drawings moved along optical flow (training adds the network&apos;s correction)</source>
        <translation>モデルはまだありません：オプティカルフローに沿って絵を移動します（学習するとネットワークの補正が加わります）</translation>
    </message>
    <message>
        <source>Generating ×%1 from motion alone (no model yet): the drawings moved along optical flow</source>
        <translation>動きだけから ×%1 を生成しています（モデルなし）：オプティカルフローに沿って絵を移動</translation>
    </message>
    <message>
        <source>&amp;Inbetween Here (○)</source>
        <translation>ここに中割り (○)(&amp;I)</translation>
    </message>
    <message>
        <source>Write or take away a ○ at this frame: the inbetween goes exactly there, a quarter, half or three quarters of the way to the next drawing as the frame lies in the hold</source>
        <translation>このコマに ○ を付ける／外す: 中割りはちょうどここに入り、止めの中でのコマの位置に応じて次の絵までの 1/4、1/2、3/4 の位置になります</translation>
    </message>
    <message numerus="yes">
        <source>The sheet has ○ marks. Replace it by one drawing every %n frame(s), without marks?</source>
        <translation>
            <numerusform>シートには ○ の印があります。印なしで %n コマ打ちに置き換えますか？</numerusform>
        </translation>
    </message>
    <message>
        <source>Marks go on the drawings&apos; timing: turn off Show Generated first</source>
        <translation>印は絵のタイミングに付けます。先に「生成した中割りを表示」をオフにしてください</translation>
    </message>
    <message numerus="yes">
        <source>○ at frame %1: the inbetween %2 of the way from %3 to %4. Inbetweens now go only where the sheet has ○ (%n mark(s)).</source>
        <translation>
            <numerusform>%1 コマ目に ○: %3 から %4 への %2 の位置の中割りです。これからは中割りはシートの ○ の所だけに入ります（印 %n 個）。</numerusform>
        </translation>
    </message>
    <message>
        <source>○ taken away at frame %1.</source>
        <translation>%1 コマ目の ○ を外しました。</translation>
    </message>
    <message>
        <source>○ taken away at frame %1. No ○ left: inbetweens go between every two drawings again.</source>
        <translation>%1 コマ目の ○ を外しました。○ がなくなったので、中割りはまた隣り合うすべての絵の間に入ります。</translation>
    </message>
    <message>
        <source>The timing is kept in the project from now on; %1 is left as it was.</source>
        <translation>これからタイミングはプロジェクトに保存されます。%1 は元のままです。</translation>
    </message>
    <message numerus="yes">
        <source>Generated the %n inbetween(s) the ○ marks ask for %1, in %2</source>
        <translation>
            <numerusform>○ の印が求める中割り %n 枚を生成しました（%1）。保存先: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>with the cut&apos;s model</source>
        <translation>このカットのモデルで</translation>
    </message>
    <message>
        <source>Or export without the generated inbetweens (untick &quot;Include the generated inbetweens&quot;).</source>
        <translation>または中割りを含めずに書き出してください（「生成した中割りを含める」のチェックを外す）。</translation>
    </message>
    <message>
        <source>Replace files?</source>
        <translation>ファイルを置き換えますか？</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) of this export are there already (%1). Replace them?</source>
        <translation>
            <numerusform>書き出すファイルのうち %n 個がすでにあります（%1）。置き換えますか？</numerusform>
        </translation>
    </message>
    <message>
        <source>Export cancelled; nothing was replaced</source>
        <translation>書き出しを取り消しました。何も置き換えていません</translation>
    </message>
</context>
<context>
    <name>ib::OnionSkinPanel</name>
    <message>
        <source>Onion skin</source>
        <translation>オニオンスキン</translation>
    </message>
    <message>
        <source>Show the neighbouring drawings under the current one (O)</source>
        <translation>前後の絵を今の絵の下に透かして表示します（O）</translation>
    </message>
    <message>
        <source>Previous</source>
        <translation>前</translation>
    </message>
    <message>
        <source>Number of previous drawings</source>
        <translation>前の絵の枚数</translation>
    </message>
    <message>
        <source>Tint of the previous drawings</source>
        <translation>前の絵の色</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>後</translation>
    </message>
    <message>
        <source>Number of next drawings</source>
        <translation>後の絵の枚数</translation>
    </message>
    <message>
        <source>Tint of the next drawings</source>
        <translation>後の絵の色</translation>
    </message>
    <message>
        <source>Nearest opacity</source>
        <translation>いちばん近い絵の不透明度</translation>
    </message>
    <message>
        <source>Farthest opacity</source>
        <translation>いちばん遠い絵の不透明度</translation>
    </message>
    <message>
        <source>Tint strength</source>
        <translation>色の強さ</translation>
    </message>
    <message>
        <source>Show while playing</source>
        <translation>再生中も表示</translation>
    </message>
</context>
<context>
    <name>ib::TimesheetView</name>
    <message>
        <source>Timesheet</source>
        <translation>タイムシート</translation>
    </message>
    <message>
        <source>s+f</source>
        <translation>秒+コマ</translation>
    </message>
    <message>
        <source>No timing yet</source>
        <translation>タイミングはまだありません</translation>
    </message>
</context>
<context>
    <name>ib::TrainingPanel</name>
    <message>
        <source>Automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <source>CPU</source>
        <translation>CPU</translation>
    </message>
    <message>
        <source>GPU (CUDA)</source>
        <translation>GPU（CUDA）</translation>
    </message>
    <message>
        <source>Where the network runs. On the CPU, training uses all cores but one, so the window stays responsive.</source>
        <translation>ネットワークを動かす場所。CPU では 1 コアを残して学習するので、ウィンドウの操作は軽いままです。</translation>
    </message>
    <message>
        <source> min</source>
        <translation> 分</translation>
    </message>
    <message>
        <source>until stopped</source>
        <translation>止めるまで</translation>
    </message>
    <message>
        <source>Wall-clock time for this run; the model is saved when it ends</source>
        <translation>今回の学習にかける実時間。終わるとモデルを保存します</translation>
    </message>
    <message>
        <source>no target</source>
        <translation>目標なし</translation>
    </message>
    <message>
        <source>Stop when the model has been trained this many iterations in total</source>
        <translation>モデルの学習が通算でこの反復回数に達したら止めます</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>プリセット</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>デバイス</translation>
    </message>
    <message>
        <source>Time budget</source>
        <translation>学習時間</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>反復回数</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>再開</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Train the network on this cut&apos;s drawings</source>
        <translation>このカットの絵でネットワークを学習します</translation>
    </message>
    <message>
        <source>Stop training; the model is saved and can be continued later</source>
        <translation>学習を止めます。モデルは保存され、後で続きから学習できます</translation>
    </message>
    <message>
        <source>Not started</source>
        <translation>未開始</translation>
    </message>
    <message>
        <source>loss</source>
        <translation>損失</translation>
    </message>
    <message>
        <source>smoothed</source>
        <translation>平滑化</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>反復</translation>
    </message>
    <message>
        <source>Prediction (drawings 1 and 3 → 2)</source>
        <translation>予測（1 枚目と 3 枚目 → 2 枚目）</translation>
    </message>
    <message>
        <source>The model&apos;s prediction appears here while it trains</source>
        <translation>学習中はここにモデルの予測が表示されます</translation>
    </message>
    <message>
        <source>Training… %p%</source>
        <translation>学習中… %p%</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>一時停止中</translation>
    </message>
    <message>
        <source>Stopping, saving the model…</source>
        <translation>停止中。モデルを保存しています…</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>続ける</translation>
    </message>
    <message>
        <source>Continue training the saved model from iteration %1</source>
        <translation>保存済みのモデルを反復 %1 から続けて学習します</translation>
    </message>
    <message>
        <source>Open a cut to train</source>
        <translation>学習するにはカットを開いてください</translation>
    </message>
    <message>
        <source>Saved model at iteration %1</source>
        <translation>反復 %1 の保存済みモデル</translation>
    </message>
    <message>
        <source>iteration %1 · %2 it/s · ETA %3 · loss %4</source>
        <translation>反復 %1 · %2 回/秒 · 残り %3 · 損失 %4</translation>
    </message>
    <message>
        <source>Prediction at iteration %1 (drawings 1 and 3 → 2)</source>
        <translation>反復 %1 での予測（1 枚目と 3 枚目 → 2 枚目）</translation>
    </message>
    <message>
        <source>Random weights</source>
        <translation>ランダムな重み</translation>
    </message>
    <message>
        <source>Another cut&apos;s model…</source>
        <translation>別カットのモデル…</translation>
    </message>
    <message>
        <source>A new model can start from the model of another cut with the same preset, the previous cut of the same character for example, instead of random weights</source>
        <translation>新しいモデルを、ランダムな重みではなく同じプリセットの別カット（たとえば同じキャラクターの前のカット）のモデルから始められます</translation>
    </message>
    <message>
        <source>Start from</source>
        <translation>開始元</translation>
    </message>
    <message>
        <source>Start from another cut&apos;s model</source>
        <translation>別カットのモデルから開始</translation>
    </message>
    <message>
        <source>Models (*.pt *.ibm);;All files (*)</source>
        <translation>モデル (*.pt *.ibm);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Training loss per iteration (faint) and its moving average (strong), log scale</source>
        <translation>反復ごとの学習損失（薄い線）とその移動平均（濃い線）、対数目盛</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>既定</translation>
    </message>
    <message>
        <source>Random weights; a line-art cut too short to check a correction learned from it starts from the line-art model shipped with the app, checked on the cut</source>
        <translation>ランダムな重み。ただし、学んだ補正を確かめられないほど短い線画のカットは、アプリ付属の線画モデルから始め、そのカットの絵で確かめます</translation>
    </message>
</context>
<context>
    <name>ib::TrainingWorker</name>
    <message>
        <source>Training is already running</source>
        <translation>すでに学習中です</translation>
    </message>
    <message>
        <source>Training needs a cut of at least 3 drawings</source>
        <translation>学習には絵が 3 枚以上あるカットが必要です</translation>
    </message>
    <message>
        <source>Unknown training preset &apos;%1&apos;</source>
        <translation>学習プリセット「%1」はありません</translation>
    </message>
    <message>
        <source>Cannot prepare training: %1</source>
        <translation>学習を準備できません: %1</translation>
    </message>
    <message>
        <source>No model file yet</source>
        <translation>モデルファイルはまだありません</translation>
    </message>
</context>
<context>
    <name>ib::Viewer</name>
    <message>
        <source>Drawing viewer</source>
        <translation>絵のビューアー</translation>
    </message>
    <message>
        <source>Open a cut: File &gt; Open Cut, drop a folder here, or File &gt; Open Sample Cut</source>
        <translation>カットを開くには「ファイル &gt; カットを開く」、ここにフォルダーをドロップ、または「ファイル &gt; サンプルカットを開く」</translation>
    </message>
</context>
</TS>
